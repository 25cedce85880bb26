// The error types live in the public API (include/tilth/errors.h): the program and the
// library throw the same ones.
#pragma once

#include "tilth/errors.h"

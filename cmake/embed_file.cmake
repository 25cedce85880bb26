# cmake -DINPUT=FILE -DOUTPUT=FILE.cpp -DSYMBOL=NAME -P embed_file.cmake
# Writes FILE.cpp defining tilth::embedded::NAME, a std::string_view of FILE's bytes, so that
# the program carries its templates and vendored scripts (no install folder to find).
file(READ "${INPUT}" hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
get_filename_component(name "${INPUT}" NAME)
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${name} by cmake/embed_file.cmake: do not edit.\n"
  "#include <string_view>\n"
  "namespace tilth::embedded {\n"
  "namespace {\nconst char ${SYMBOL}_bytes[] = {${bytes} 0};\n}  // namespace\n"
  "extern const std::string_view ${SYMBOL};\n"
  "const std::string_view ${SYMBOL}(${SYMBOL}_bytes, sizeof(${SYMBOL}_bytes) - 1);\n"
  "}  // namespace tilth::embedded\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")

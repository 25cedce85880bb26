# tilth_photo: the mixing index from a photograph (OpenCV: perspective transform, HSV and
# Lab thresholds), on the index code of tilth_metrics.
add_library(tilth_photo photo_index.cpp)
target_link_libraries(tilth_photo PUBLIC tilth_metrics tilth_opencv PRIVATE fmt::fmt tilth_warnings)

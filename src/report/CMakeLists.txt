add_library(tilth_report csv.cpp series.cpp page.cpp run_report.cpp study_report.cpp)
target_link_libraries(tilth_report PUBLIC tilth_core tilth_post PRIVATE yaml-cpp tilth_warnings)
# The page carries its scripts and styles inline: it opens offline, from the file system.
tilth_embed(tilth_report uplot_js ${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.iife.min.js)
tilth_embed(tilth_report uplot_css ${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.min.css)
tilth_embed(tilth_report report_js report.js)
tilth_embed(tilth_report report_css report.css)

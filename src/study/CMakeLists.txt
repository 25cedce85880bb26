# tilth_study: the study runner (study files, designs, runs as processes, resume) and its
# report (tables, Pareto fronts, plots through gnuplot); doe/: designed experiments in coded
# units and their response models with the analysis of variance.
add_library(tilth_study study_file.cpp design.cpp runner.cpp report.cpp analysis.cpp
            doe/coded_design.cpp doe/response_model.cpp)
target_link_libraries(tilth_study PUBLIC tilth_couple tilth_scene Eigen3::Eigen
                      PRIVATE yaml-cpp tilth_warnings Boost::headers)

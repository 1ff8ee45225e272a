add_executable(report_plot report_plot.c)
target_link_libraries(report_plot PRIVATE blcommon)

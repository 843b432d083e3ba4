# Report plots: line charts rendered to PNG with QImage + QPainter (Qt5 Gui, no Widgets), offscreen,
# from the plot specs the core's procedures declare. The min/max decimation is the core's
# (core/plot/decimation.cpp), the same as the console's live plots use, so a report shows the same
# spikes; nothing here comes from widgets/, so it builds without the console.
add_library(capek_report STATIC chart.cpp report_plots.cpp cleaning_figures.cpp)
target_include_directories(capek_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capek_report PUBLIC capek_core Qt5::Gui)

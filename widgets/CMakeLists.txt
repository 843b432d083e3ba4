# The operator console's widgets: panels, plots, the 3D view and the facade over the core's
# worker thread. No control logic lives here (shared/docs/architecture.md).
set(CMAKE_AUTOMOC ON)
# Qt's `signals` macro would clash with the core's IoBox::signals.
add_compile_definitions(QT_NO_KEYWORDS)
add_library(capek_widgets STATIC
  arm_view.cpp
  brush_panel.cpp
  calibration_wizard.cpp
  cause_texts.cpp
  check_dialog.cpp
  confirmation.cpp
  console_link.cpp
  controller_facade.cpp
  controller_facade_activities.cpp
  controller_facade_cleaning.cpp
  clean_panel.cpp
  gui_asker.cpp
  result_text.cpp
  run_texts.cpp
  phrase_texts.cpp
  link_texts.cpp
  check_texts.cpp
  config_texts.cpp
  run_meta.cpp
  experiment_form.cpp
  experiment_texts.cpp
  experiments_panel.cpp
  language.cpp
  main_window.cpp
  plot_axis.cpp
  plot_frame.cpp
  plot_panel.cpp
  plot_style.cpp
  recording_panel.cpp
  replay_data.cpp
  replay_info.cpp
  replay_loader.cpp
  replay_plots.cpp
  replay_window.cpp
  safety_panel.cpp
  sample_history.cpp
  screen_fit.cpp
  series_layer.cpp
  settings_editor.cpp
  stop_banner.cpp
  target_text.cpp
  help_menu.cpp
  texts.cpp
  timing_panel.cpp
)
target_include_directories(capek_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(capek_widgets PRIVATE CAPEK_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(capek_widgets PRIVATE capek_version)  # capek_version.hpp
target_sources(capek_widgets PRIVATE $<TARGET_OBJECTS:capek_translations>)
target_link_libraries(capek_widgets PUBLIC capek_core capek_report Qt5::Widgets Qt5::Charts Qt5::OpenGL OpenGL::GL)
add_dependencies(capek_widgets capek_translations)


# The operator console (Qt5 Widgets) over the controller core.
set(CMAKE_AUTOMOC ON)
# Qt's `signals` macro would clash with the core's IoBox::signals.
add_compile_definitions(QT_NO_KEYWORDS)
add_executable(capek-console main.cpp)
target_link_libraries(capek-console PRIVATE capek_widgets capek_version)
set_target_properties(capek-console PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS capek-console RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_subdirectory(capek)
if(CAPEK_BUILD_CONSOLE)
  add_subdirectory(capek-console)
endif()

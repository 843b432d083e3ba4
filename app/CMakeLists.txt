add_subdirectory(capek)
add_subdirectory(capek-sim)

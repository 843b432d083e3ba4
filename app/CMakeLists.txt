add_subdirectory(capek)

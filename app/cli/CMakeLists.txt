# The command-line parsing shared by capek and capek-sim (plain C++, no dependencies): options by
# name, a value is never another option, one-line errors naming the argument.
add_library(capek_cli_args STATIC cli_args.cpp)
target_include_directories(capek_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

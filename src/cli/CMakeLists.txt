# src/cli: what every plain C++ executable shares: the guarded main() (one
# error line and an exit status for anything thrown) and CLI11 for options.
find_package(CLI11 CONFIG REQUIRED)

add_library(finesCli INTERFACE)
target_include_directories(finesCli INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(finesCli INTERFACE CLI11::CLI11)

# The `wallbench` CLI: the only target that links both the core and the driver.
add_executable(wallbench main.cpp)
target_link_libraries(wallbench PRIVATE wallbench_core wallbench_driver CLI11::CLI11)
install(TARGETS wallbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

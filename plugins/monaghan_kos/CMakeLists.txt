wallbench_add_plugin(NAME monaghan_kos SOURCES monaghan_kos.cpp REGISTER register.cpp)

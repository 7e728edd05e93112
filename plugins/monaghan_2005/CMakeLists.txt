wallbench_add_plugin(NAME monaghan_2005 SOURCES monaghan_2005.cpp REGISTER register.cpp)

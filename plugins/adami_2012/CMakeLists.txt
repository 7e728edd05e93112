wallbench_add_plugin(NAME adami_2012 SOURCES adami_2012.cpp REGISTER register.cpp)

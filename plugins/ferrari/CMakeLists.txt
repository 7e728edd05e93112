wallbench_add_plugin(NAME ferrari SOURCES ferrari.cpp REGISTER register.cpp)

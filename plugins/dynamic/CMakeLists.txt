wallbench_add_plugin(NAME dynamic SOURCES dynamic.cpp REGISTER register.cpp)

wallbench_add_plugin(NAME mdbc SOURCES mdbc.cpp REGISTER register.cpp)

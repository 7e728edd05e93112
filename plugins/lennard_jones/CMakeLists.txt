wallbench_add_plugin(NAME lennard_jones SOURCES lennard_jones.cpp REGISTER register.cpp)

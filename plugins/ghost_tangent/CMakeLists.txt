wallbench_add_plugin(NAME ghost_tangent SOURCES ghost_tangent.cpp REGISTER register.cpp)

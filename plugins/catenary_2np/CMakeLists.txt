wallbench_add_plugin(NAME catenary_2np SOURCES catenary_2np.cpp REGISTER register.cpp)

// One translation unit that includes WALLBENCH_PROBE_HEADER and nothing else: built against one
// layer's target by tests/layering/CMakeLists.txt to show which headers that layer can reach.
#include WALLBENCH_PROBE_HEADER

int wallbench_layering_probe() { return 0; }

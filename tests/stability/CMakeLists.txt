# The stability limits of `hotbed run --explain` (lib/sim/stability.h, docs/stability.md): the paper
# scene's numbers against hand computation, and agreement with what the run refuses.
hotbed_test(test_stability SOURCES test_stability.cpp COMPONENTS sim LABELS unit)

# The simulated arm (plant: Simbody and MuJoCo) and its drawing (viewer), apart: the runner
# links only the plant's interface; the program loads each engine and the viewer as a module
# (modules/). Only these targets include SimTK headers (their public headers are
# SimTK-free). Debian's Simbody 3.7 changes class layout under NDEBUG (docs/toolchain.md): never
# define it here.
add_subdirectory(modules)
add_subdirectory(plant)
add_subdirectory(viewer)

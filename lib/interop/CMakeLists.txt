# hotbed_interop: a scene as another code's case (hotbed export liggghts, hotbed export openfoam;
# docs/scale-out.md). The way back in is the arrangement type liggghts_dump in lib/dem.
hotbed_component(interop DIRS . DEPS core io dem gas closures sim)

# The lobes build on 03's light-map module (the surfaces, the bake, the multiply pass).
bl_add_module(bl_lobes SOURCES lobes.c SHADERS lobes_shaders.h lobes.glsl LINKS bl_lightmap)
bl_add_sample(04_lightmap_add main.c LINKS bl_lobes)

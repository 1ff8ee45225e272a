# 04 reuses 03's light-map module (the surfaces, the bake, the multiply pass) and its shaders.
bl_add_sample(04_lightmap_add main.c lobes.c ${PROJECT_SOURCE_DIR}/03_lightmap/lightmap.c)
target_include_directories(04_lightmap_add PRIVATE ${PROJECT_SOURCE_DIR}/03_lightmap)
bl_embed_shaders(04_lightmap_add lightmap_shaders.h ../03_lightmap/lightmap.glsl ../03_lightmap/surface.glsl)
bl_embed_shaders(04_lightmap_add lobes_shaders.h lobes.glsl)

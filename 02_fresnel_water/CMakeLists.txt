bl_add_sample(02_fresnel_water main.c water.c fresnel.c ${PROJECT_SOURCE_DIR}/01_reflection/mirror.c)
target_include_directories(02_fresnel_water PRIVATE ${PROJECT_SOURCE_DIR}/01_reflection)
bl_embed_shaders(02_fresnel_water water_shaders.h water.glsl)

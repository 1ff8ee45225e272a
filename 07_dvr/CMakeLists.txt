# 07 shows the resize on 02's water scene: it reuses 02's water module and 01's mirror math.
bl_add_sample(07_dvr main.c dvr.c ${PROJECT_SOURCE_DIR}/02_fresnel_water/water.c
              ${PROJECT_SOURCE_DIR}/02_fresnel_water/fresnel.c ${PROJECT_SOURCE_DIR}/01_reflection/mirror.c)
target_include_directories(07_dvr PRIVATE ${PROJECT_SOURCE_DIR}/02_fresnel_water ${PROJECT_SOURCE_DIR}/01_reflection)
bl_embed_shaders(07_dvr dvr_shaders.h dvr.glsl)
bl_embed_shaders(07_dvr water_shaders.h ../02_fresnel_water/water.glsl)

# The full room composes the modules of 01-08 from their folders (and their shaders), copying none.
set(modules ${PROJECT_SOURCE_DIR})
bl_add_sample(99_full_scene main.c ${modules}/01_reflection/mirror.c ${modules}/02_fresnel_water/water.c
              ${modules}/02_fresnel_water/fresnel.c ${modules}/03_lightmap/lightmap.c ${modules}/04_lightmap_add/lobes.c
              ${modules}/05_bumpmap/emboss.c ${modules}/06_texture3d/texgen.c ${modules}/07_dvr/dvr.c)
target_include_directories(99_full_scene PRIVATE ${modules}/01_reflection ${modules}/02_fresnel_water ${modules}/03_lightmap
                           ${modules}/04_lightmap_add ${modules}/05_bumpmap ${modules}/06_texture3d ${modules}/07_dvr)
bl_embed_shaders(99_full_scene water_shaders.h ../02_fresnel_water/water.glsl)
bl_embed_shaders(99_full_scene lightmap_shaders.h ../03_lightmap/lightmap.glsl ../03_lightmap/surface.glsl)
bl_embed_shaders(99_full_scene lobes_shaders.h ../04_lightmap_add/lobes.glsl)
bl_embed_shaders(99_full_scene dvr_shaders.h ../07_dvr/dvr.glsl)
bl_embed_shaders(99_full_scene bump_shaders.h ../05_bumpmap/bump.glsl)
bl_embed_shaders(99_full_scene texture3d_shaders.h ../06_texture3d/texture3d.glsl)
if(BL_WEB) # 06's slices, for its module
  foreach(k 1 2 3 4)
    bl_web_data(99_full_scene ${modules}/06_texture3d/slices/slice_${k}.png /share/06_texture3d/slice_${k}.png)
  endforeach()
endif()

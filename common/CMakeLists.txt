# common/: the kit a lesson's code includes (kit/, library blkit), and the harness that runs a lesson
# (harness/, library blharness: the run loop, the command line, the outputs, the step-through, the
# bench, the backends, the input, the panel, the page). A lesson's module sees the kit alone (its
# library links blkit, whose include path has no harness); its main.c links blharness, for sample.h
# (tests: layers.house). The harness builds on the kit and on 08_flybox's module (the Flybox
# protocol, read for any sample).
set(kit_sources kit/gl.c kit/shader.c kit/mesh.c kit/texture.c kit/camera.c kit/hud.c kit/target.c kit/room.c
  kit/image.c kit/json.c kit/text.c kit/module.c)
set(kit_shaders kit/shaders/lit.glsl kit/shaders/hud.glsl)
set(harness_sources harness/app.c harness/app_checks.c harness/report.c harness/controls.c harness/outputs.c harness/overlay.c harness/render.c
  harness/cli.c harness/cli_words.c harness/cli_help.c harness/step.c harness/step_view.c harness/pixel_history.c harness/contact_sheet.c harness/bench.c harness/bench_calibrate.c harness/bench_report.c harness/files.c harness/files_place.c harness/run_limits.c
  harness/image_out.c harness/input.c harness/progress.c harness/truth_view.c)
set(harness_shaders harness/shaders/fullscreen.glsl harness/shaders/fill.glsl harness/shaders/accumulate.glsl
  harness/shaders/samples_differ.glsl harness/shaders/difference.glsl harness/shaders/term_shown.glsl
  harness/shaders/fragment_count.glsl)

if(BL_WEB)
  add_library(blkit STATIC ${kit_sources})
  bl_embed_shaders(blkit kit_shaders.h ${kit_shaders})
  target_include_directories(blkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/kit ${CMAKE_CURRENT_BINARY_DIR})
  target_include_directories(blkit SYSTEM PUBLIC ${STB_INCLUDE_DIR}) # the host's, copied: not ours to warn about
  target_link_libraries(blkit PUBLIC m)
  # One backend, the page's canvas; no modules to load (OpenImageIO and the animations stay native).
  add_library(blharness STATIC ${harness_sources} harness/input_web.c harness/backend_web.c harness/web.c)
  bl_embed_shaders(blharness harness_shaders.h ${harness_shaders})
  target_include_directories(blharness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
  target_compile_definitions(blharness PRIVATE BL_VERSION="${PROJECT_VERSION}")
  target_link_libraries(blharness PUBLIC blkit bl_flybox)
  return()
endif()

add_library(blkit STATIC ${kit_sources})
bl_embed_shaders(blkit kit_shaders.h ${kit_shaders})
target_include_directories(blkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/kit ${STB_INCLUDE_DIR} ${GLCOREARB_INCLUDE_DIR})
target_link_libraries(blkit PUBLIC PkgConfig::CGLM m PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(blkit bl_oiio)

add_library(blharness STATIC ${harness_sources} harness/input_native.c harness/backend_glfw.c
  harness/backend_osmesa.c harness/backend_egl.c harness/backend_list.c)
bl_embed_shaders(blharness harness_shaders.h ${harness_shaders})
target_include_directories(blharness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
find_package(Threads REQUIRED)
target_compile_definitions(blharness PRIVATE BL_VERSION="${PROJECT_VERSION}")
# Neither OSMesa nor the image modules are linked: each is loaded with dlopen when first needed.
target_link_libraries(blharness PUBLIC blkit bl_flybox Threads::Threads PRIVATE PkgConfig::GLFW PkgConfig::EGL
                      ${CMAKE_DL_LIBS})
add_dependencies(blharness bl_anim bl_panel)
if(BL_SANITIZE)
  # Keeps dlopen()ed drivers loaded to the end, so LeakSanitizer can tell whose leak it sees (see the
  # file). An interface source: compiled into each executable, exported for the drivers to bind to.
  target_sources(blharness INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/harness/sanitizer_keep_modules.c)
  target_link_options(blharness INTERFACE -Wl,--export-dynamic-symbol=dlclose)
endif()

# The OpenImageIO shim (the project's one C++ file but the panel), a module in <build>/lib/.
add_library(bl_oiio MODULE kit/image_oiio.cpp)
target_include_directories(bl_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/kit)
target_link_libraries(bl_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(bl_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The window's panel (Dear ImGui, the second C++ shim), a module beside it: the backends' sources are
# Debian's, compiled here, and not ours to warn about, nor to sanitize: ImGui 1.86's GL loader (Debian
# 12) declares its table of 54 function pointers as ptr[53] inside a union 54 pointers long, and
# fills it by index, which UBSan's bounds check stops at (1.90, Debian 13, has it right).
add_library(bl_panel MODULE harness/panel_imgui.cpp ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
  ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
set_source_files_properties(${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
  PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=all")
target_include_directories(bl_panel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/harness ${CMAKE_CURRENT_SOURCE_DIR}/kit
                           ${IMGUI_INCLUDEDIR}/backends ${GLCOREARB_INCLUDE_DIR})
target_link_libraries(bl_panel PRIVATE PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::CGLM ${CMAKE_DL_LIBS})
set_target_properties(bl_panel PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The animation module (GIF and WebP), beside it.
add_library(bl_anim MODULE harness/animation.c)
target_include_directories(bl_anim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/harness ${CMAKE_CURRENT_SOURCE_DIR}/kit)
target_link_libraries(bl_anim PRIVATE PkgConfig::MAGICK PkgConfig::GIF PkgConfig::WEBPMUX m)
# MagickCore 6 or 7 (Debian 12 or 13): animation.c picks the API by pkg-config's major version.
string(REGEX MATCH "^[0-9]+" magickcore_major "${MAGICK_VERSION}")
target_compile_definitions(bl_anim PRIVATE BL_MAGICKCORE_MAJOR=${magickcore_major})
set_target_properties(bl_anim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

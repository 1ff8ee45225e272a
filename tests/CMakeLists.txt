# Debian's python3, where Debian's python3-matplotlib and python3-pil are (a python3 earlier on the
# PATH, pyenv's say, has neither).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(TOOLS ${CMAKE_CURRENT_SOURCE_DIR}/tools)
set(TEST_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${TEST_OUT})

# bl_unit_test(name source library...): a lesson's pure math (no GL), in its folder beside its
# image tests, with check.h; the test is unit.NAME.
function(bl_unit_test name source)
  add_executable(test_${name} ${source})
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_link_libraries(test_${name} PRIVATE ${ARGN})
  add_test(NAME unit.${name} COMMAND test_${name})
endfunction()
# Benches (built, run by scripts/report.sh, never by the tests: they measure time).
add_executable(bench_flybox_poll bench/flybox_poll.c)
target_link_libraries(bench_flybox_poll PRIVATE blharness)
# The fuzz targets (tests/fuzz/fuzz_NAME.c, seeds in fuzz/NAME_seeds/): their seeds replayed always
# (for the record parser with every one-byte change and truncation), and fuzzed for a bounded time by
# libFuzzer where clang is installed. The targets: the Flybox record parser, the command line
# parser, and the image comparison path (bl_image_read, then bl_image_compare).
function(bl_fuzz_replay_test name)
  add_executable(fuzz_${name}_replay fuzz/fuzz_${name}.c)
  target_compile_definitions(fuzz_${name}_replay PRIVATE REPLAY)
  target_link_libraries(fuzz_${name}_replay PRIVATE blharness)
  file(GLOB seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}_seeds/*)
  add_test(NAME fuzz.${name}.seeds COMMAND fuzz_${name}_replay ${seeds})
endfunction()
# bl_fuzz_test(name fuzzer [libFuzzer options]): 4 s of libFuzzer on a copy of the seeds as the
# corpus, so the committed ones stay as they are.
function(bl_fuzz_test name fuzzer)
  add_test(NAME fuzz.${name} COMMAND sh -c "rm -rf \"$1\" && cp -r \"$2\" \"$1\" && \"$0\" -max_total_time=4 -timeout=5 ${ARGN} \"$1\""
           ${fuzzer} ${TEST_OUT}/${name}_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}_seeds)
endfunction()
foreach(name flybox cli image)
  bl_fuzz_replay_test(${name})
endforeach()
# Every scene texture read passes bl_lod_bias: each supersampled sample reads at its own footprint.
# Every shader the samples build, as the loader assembles it, through Khronos' glslangValidator in
# both dialects (GLSL 3.30, GLSL ES 3.00); and a frame as apitrace records it: a debug group a pass.
add_test(NAME shaders.reference_compiler COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/glslang_test.py
         ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(shaders.reference_compiler PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME frames.apitrace COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/apitrace_test.py
         ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(frames.apitrace PROPERTIES SKIP_RETURN_CODE 77)
# Every vertex shader's position is BL_JITTERED(...), written where it applies; no renamed main.
add_test(NAME shaders.jittered COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/jittered.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME shaders.texture_reads COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/texture_reads.py
         ${PROJECT_SOURCE_DIR})
add_executable(test_image unit/test_image.c)
target_link_libraries(test_image PRIVATE blharness)
add_test(NAME unit.image COMMAND test_image ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/image_seeds)
find_program(CLANG_FOR_FUZZING NAMES clang clang-16 clang-15 clang-14)
find_program(CLANGXX_FOR_FUZZING NAMES clang++ clang++-16 clang++-15 clang++-14)
# A clang without its sanitizer and libFuzzer runtimes (Debian's emscripten brings clang, not
# libclang-rt-N-dev) cannot link a fuzzer: the targets are left out rather than failing the build.
foreach(compiler CLANG_FOR_FUZZING CLANGXX_FOR_FUZZING)
  if(${compiler})
    set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe)
    file(WRITE ${probe}.c "#include <stddef.h>\n#include <stdint.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }\n")
    execute_process(COMMAND ${${compiler}} -fsanitize=fuzzer,address,undefined -x c ${probe}.c -o ${probe}
                    RESULT_VARIABLE probe_status OUTPUT_QUIET ERROR_QUIET)
    file(REMOVE ${probe} ${probe}.c)
    if(NOT probe_status EQUAL 0)
      message(STATUS "${${compiler}} cannot link a libFuzzer target (its runtime, libclang-rt-*-dev, is missing): the fuzz targets are left out, their seeds still replayed")
      set(${compiler} "")
    endif()
  endif()
endforeach()
if(CLANG_FOR_FUZZING)
  set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_flybox)
  add_custom_command(OUTPUT ${fuzzer}
    COMMAND ${CLANG_FOR_FUZZING} -g -O1 -fsanitize=fuzzer,address,undefined -D_POSIX_C_SOURCE=200809L
            -I${PROJECT_SOURCE_DIR}/08_flybox
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_flybox.c ${PROJECT_SOURCE_DIR}/08_flybox/flybox.c
            ${PROJECT_SOURCE_DIR}/08_flybox/serial.c -lm -o ${fuzzer}
    DEPENDS fuzz/fuzz_flybox.c ${PROJECT_SOURCE_DIR}/08_flybox/flybox.c ${PROJECT_SOURCE_DIR}/08_flybox/serial.c
    COMMENT "Building the libFuzzer target for the Flybox record parser" VERBATIM)
  add_custom_target(fuzz_flybox ALL DEPENDS ${fuzzer})
  set(cli_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_cli)
  add_custom_command(OUTPUT ${cli_fuzzer}
    COMMAND ${CLANG_FOR_FUZZING} -g -O1 -fsanitize=fuzzer,address,undefined -D_POSIX_C_SOURCE=200809L
            -I${PROJECT_SOURCE_DIR}/common/harness -I${PROJECT_SOURCE_DIR}/common/kit -I${PROJECT_SOURCE_DIR}/08_flybox
            -I${GLCOREARB_INCLUDE_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_cli.c ${PROJECT_SOURCE_DIR}/common/harness/cli.c
            ${PROJECT_SOURCE_DIR}/common/harness/cli_words.c ${PROJECT_SOURCE_DIR}/common/harness/cli_help.c
            ${PROJECT_SOURCE_DIR}/common/kit/gl.c ${PROJECT_SOURCE_DIR}/08_flybox/serial.c -lm -o ${cli_fuzzer}
    DEPENDS fuzz/fuzz_cli.c ${PROJECT_SOURCE_DIR}/common/harness/cli.c ${PROJECT_SOURCE_DIR}/common/harness/cli_words.c
            ${PROJECT_SOURCE_DIR}/common/harness/cli_help.c ${PROJECT_SOURCE_DIR}/common/kit/gl.c
    COMMENT "Building the libFuzzer target for the command line parser" VERBATIM)
  add_custom_target(fuzz_cli ALL DEPENDS ${cli_fuzzer})
  # The image path: image.c and the shim built with clang too (a module of its own, instrumented, so
  # the fuzzer sees its branches; OpenImageIO itself is not instrumented).
  if(CLANGXX_FOR_FUZZING)
    set(image_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_image)
    set(image_fuzzer_module ${CMAKE_CURRENT_BINARY_DIR}/fuzz_image_oiio.so)
    add_custom_command(OUTPUT ${image_fuzzer} ${image_fuzzer_module}
      COMMAND ${CLANGXX_FOR_FUZZING} -g -O1 -fPIC -shared -fsanitize=address,undefined,fuzzer-no-link ${OIIO_CFLAGS}
              -I${PROJECT_SOURCE_DIR}/common/kit ${PROJECT_SOURCE_DIR}/common/kit/image_oiio.cpp ${OIIO_LINK_LIBRARIES}
              -o ${image_fuzzer_module}
      # C sources, linked by the C++ driver: the module's UBSan checks need the C++ part of the runtime.
      COMMAND ${CLANGXX_FOR_FUZZING} -g -O1 -fsanitize=fuzzer,address,undefined -D_POSIX_C_SOURCE=200809L
              -I${PROJECT_SOURCE_DIR}/common/kit -I${STB_INCLUDE_DIR} -x c ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_image.c
              ${PROJECT_SOURCE_DIR}/common/kit/image.c ${PROJECT_SOURCE_DIR}/common/kit/module.c
              ${PROJECT_SOURCE_DIR}/common/kit/text.c -x none -ldl -lm -o ${image_fuzzer}
      DEPENDS fuzz/fuzz_image.c ${PROJECT_SOURCE_DIR}/common/kit/image.c ${PROJECT_SOURCE_DIR}/common/kit/image_oiio.cpp
              ${PROJECT_SOURCE_DIR}/common/kit/module.c ${PROJECT_SOURCE_DIR}/common/kit/text.c
      COMMENT "Building the libFuzzer target for the image comparison path" VERBATIM)
    add_custom_target(fuzz_image ALL DEPENDS ${image_fuzzer})
    bl_fuzz_test(image ${image_fuzzer} -rss_limit_mb=4096)
    # The asan preset's suppressions (OpenImageIO's own leaks), and its DTLS workaround (see the preset).
    # The path quoted: the sanitizers' option parser ends a value at a space (a checkout in "My Projects").
    set_tests_properties(fuzz.image PROPERTIES ENVIRONMENT
      "BL_OIIO_MODULE=${image_fuzzer_module};LSAN_OPTIONS=suppressions='${PROJECT_SOURCE_DIR}/tests/lsan.supp';ASAN_OPTIONS=intercept_tls_get_addr=0")
  endif()
  bl_fuzz_test(cli ${cli_fuzzer})
  bl_fuzz_test(flybox ${fuzzer})
endif()
add_executable(test_keys unit/test_keys.c)
target_link_libraries(test_keys PRIVATE blharness)
add_test(NAME unit.keys COMMAND test_keys)
add_executable(test_json unit/test_json.c)
target_link_libraries(test_json PRIVATE blharness)
add_test(NAME unit.json COMMAND test_json)
add_executable(test_shader unit/test_shader.c)
target_link_libraries(test_shader PRIVATE blharness)
add_test(NAME unit.shader COMMAND test_shader)
set_tests_properties(unit.shader PROPERTIES SKIP_RETURN_CODE 77)
add_executable(test_mesh unit/test_mesh.c)
target_link_libraries(test_mesh PRIVATE blharness)
add_test(NAME unit.mesh COMMAND test_mesh)
if(BL_SANITIZE)
  # LeakSanitizer, with the suppressions the asan preset uses, still catches a leak of ours.
  add_executable(sanitizer_leak_is_reported sanitize/leak_is_reported.c)
  target_link_libraries(sanitizer_leak_is_reported PRIVATE blharness)
  add_test(NAME sanitizer.leak_is_reported COMMAND sanitizer_leak_is_reported)
  set_tests_properties(sanitizer.leak_is_reported PROPERTIES
    PASS_REGULAR_EXPRESSION "Direct leak of 4242 byte.* in leak_on_purpose"
    FAIL_REGULAR_EXPRESSION "unknown module")
endif()

# bl_image_test(sample case rounding edges args...): image.SAMPLE.CASE, a frame against its golden
# SAMPLE/CASE.png (image_test.py):
# at most `rounding` % of its pixels off by more than 8/255 and `edges` % by more than 0.25, set per
# test from the spread measured between rasterisers (tests/README.md).
function(bl_image_test sample case rounding edges)
  add_test(NAME image.${sample}.${case}
    COMMAND Python3::Interpreter ${TOOLS}/image_test.py $<TARGET_FILE:${sample}>
            ${CMAKE_CURRENT_SOURCE_DIR}/${sample}/${case}.png ${TEST_OUT}/${sample}.${case}.png
            --rounding ${rounding} --edges ${edges} -- ${ARGN})
  set_tests_properties(image.${sample}.${case} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()
# bl_anisotropic_image_test(sample case iso_case iso_method rounding edges args...): bl_image_test
# for a frame that filters anisotropically, which the GL leaves to the implementation: judged
# against its twin rendered with iso_method on the same GL, and the golden iso_case of that twin
# (image_test.py --anisotropic).
function(bl_anisotropic_image_test sample case iso_case iso_method rounding edges)
  add_test(NAME image.${sample}.${case}
    COMMAND Python3::Interpreter ${TOOLS}/image_test.py $<TARGET_FILE:${sample}>
            ${CMAKE_CURRENT_SOURCE_DIR}/${sample}/${case}.png ${TEST_OUT}/${sample}.${case}.png
            --rounding ${rounding} --edges ${edges}
            --anisotropic ${CMAKE_CURRENT_SOURCE_DIR}/${sample}/${iso_case}.png --isotropic-method ${iso_method}
            -- ${ARGN})
  set_tests_properties(image.${sample}.${case} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()
# And the judgement must fail where it should, and let the implementation choose where it may:
# 06's goldens changed on purpose (the filter off, a block moved beside the surface, the filter
# reaching the whole frame, the surface's pixels weighed otherwise).
add_test(NAME image.checker_anisotropic
  COMMAND Python3::Interpreter ${TOOLS}/anisotropic_checks.py ${CMAKE_CURRENT_SOURCE_DIR}/06_texture3d/array2d_aniso.png
          ${CMAKE_CURRENT_SOURCE_DIR}/06_texture3d/array2d.png ${TEST_OUT}/anisotropic_checks)

# The comparison must fail for a real change: 01's open mirror (the reflection leaking past the
# mirror's aperture) against the closed one, under the closed one's thresholds.
add_test(NAME image.checker_catches_change
  COMMAND Python3::Interpreter ${TOOLS}/image_test.py --compare-only ${CMAKE_CURRENT_SOURCE_DIR}/01_reflection/depth.png
          ${CMAKE_CURRENT_SOURCE_DIR}/01_reflection/depth_open.png --rounding 1 --edges 0.1)
set_tests_properties(image.checker_catches_change PROPERTIES PASS_REGULAR_EXPRESSION "differs from .* beyond the thresholds")

# bl_method_image_tests(sample rounding edges methods...): bl_image_test for each method at the
# goldens' size and time, each golden named for its method.
function(bl_method_image_tests sample rounding edges)
  foreach(method ${ARGN})
    bl_image_test(${sample} ${method} ${rounding} ${edges} --size 256x144 --time 1.0 --method ${method})
  endforeach()
endfunction()

# bl_step_test(name sample [stepcheck options] -- args...): the generic step-through check.
function(bl_step_test name sample)
  add_test(NAME step.${name}
    COMMAND Python3::Interpreter ${TOOLS}/step_test.py $<TARGET_FILE:${sample}> ${TEST_OUT}/step-${name} ${ARGN})
  set_tests_properties(step.${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

# The step-through's arithmetic under any blend: every pass given add:one:one, then
# reverse_subtract:one:one, where one pass's fragments overlap; stepcheck on every pixel.
add_test(NAME step.any_blend COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/suite/any_blend.py
         ${CMAKE_BINARY_DIR}/bin)
# Samples a pixel: supersampling converges, multisampling deterministic and bounded by the GL.
add_test(NAME image.samples COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/suite/samples.py
         ${CMAKE_BINARY_DIR}/bin)
# The truth is the scene's box-filtered image: it converges, it is the same image at twice the size,
# and another way of supersampling (8x the size, reduced) agrees with it. 99 at 800x450: its knot's
# stripes, a 3D texture without a mip chain, hold its scale near 50 dB at 320x180 (49.9) and 640x360
# (50.9 on llvmpipe, 50.7 on softpipe); 800x450 gives 51.8.
foreach(sample 01_reflection 02_fresnel_water 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr
               99_full_scene)
  set(size 320x180)
  if(sample STREQUAL "99_full_scene")
    set(size 800x450)
  endif()
  add_test(NAME image.truth.${sample} COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/suite/truth.py
           ${CMAKE_BINARY_DIR}/bin ${sample} ${size})
endforeach()
include(01_reflection/tests.cmake)
include(02_fresnel_water/tests.cmake)
include(03_lightmap/tests.cmake)
include(04_lightmap_add/tests.cmake)
include(05_bumpmap/tests.cmake)
include(06_texture3d/tests.cmake)
include(07_dvr/tests.cmake)
include(08_flybox/tests.cmake)
include(99_full_scene/tests.cmake)

# The command line, for every sample built (each case: exit status, one stderr line, no file).
# bl_bad_usage_test(sample ["STATUS ARGS..."]...): the common cases plus the sample's own.
function(bl_bad_usage_test sample)
  set(cases)
  foreach(c ${ARGN})
    list(APPEND cases --case ${c})
  endforeach()
  add_test(NAME cli.bad_usage.${sample} COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_usage.py $<TARGET_FILE:${sample}> ${cases})
endfunction()
bl_bad_usage_test(01_reflection "2 --hard-case sideways" "2 --method depth --pass mask" "2 --mirror-texture quarter"
                  "2 --blend mask=add:one:one" "2 --method depth --blend texture_floor=add:one:one"
                  "2 --method render_to_texture --pass reflect_floor")
bl_bad_usage_test(02_fresnel_water "2 --grid 0" "2 --grid 1025" "2 --grid 1.5" "2 --grid x" "2 --grid")
bl_bad_usage_test(03_lightmap "2 --depth-fix polygon" "2 --lightmap-set grid" "2 --method multipass --pass single")
bl_bad_usage_test(04_lightmap_add "2 --lobe-gain -1" "2 --lobe-gain nan" "2 --lobe-gain 17" "2 --lobe-count 257"
                  "2 --lobe-count -1" "2 --method singlepass --pass lobes")
bl_bad_usage_test(05_bumpmap "2 --bump-scale -0.1" "2 --bump-scale 9" "2 --shift-texels inf" "2 --light-elevation 91"
                  "2 --tile-texcoords none" "2 --light 0,1e30,0" "2 --method reference --pass bump")
bl_bad_usage_test(06_texture3d "2 --wrap mirror" "2 --plane 1,2,3" "2 --plane 1,2,3,4,5" "2 --plane 1,,3,4" "2 --plane 1,2,3,nan"
                  "2 --speed 1000" "2 --guard maybe" "2 --slices a b c d e" "2 --slices" "1 --slices /no/such/slice.png"
                  "2 --method texture3d --pass slice_2" "2 --slices --out sl.png")
bl_bad_usage_test(07_dvr "2 --dvr 0" "2 --dvr 1.5" "2 --dvr -0.5" "2 --dvr fast" "2 --dvr" "2 --target-ms 0" "2 --target-ms -3"
                  "2 --min-factor 0" "2 --min-factor 2" "2 --filter nearest" "2 --cursor 10" "2 --cursor -5,5"
                  "2 --cursor-method software" "2 --resize-channels two" "2 --load 65" "2 --method reference --pass upscale" "2 --dvr 0x.8" "2 --dvr 0X1"
                  "2 --dvr +0x1p-1" "2 --dvr aut")
bl_bad_usage_test(08_flybox "1 --flybox /dev/no-such-flybox" "1 --flybox /dev/null" "2 --flybox-rate 300" "2 --deadzone 1"
                  "2 --deadzone nan" "2 --print-state=yes" "2 --flybox")
bl_bad_usage_test(99_full_scene "2 --dvr 0" "2 --dvr 2" "2 --dvr auto" "2 --tour=1" "1 --flybox /dev/null"
                  "2 --method reference --pass upscale" "2 --out x.gif --bench" "2 --lod-error -1" "2 --lod-error nan"
                  "2 --lod-error 101")

# The window's keys typed under Xvfb (BL_KEYS): passes, the sample's options, methods.
add_test(NAME faults.window.keys COMMAND Python3::Interpreter ${TOOLS}/window_keys.py ${CMAKE_BINARY_DIR}/bin)
# The window's Dear ImGui panel, clicked under Xvfb (BL_PANEL_CLICK): passes, methods, options.
add_test(NAME faults.window.panel COMMAND Python3::Interpreter ${TOOLS}/window_panel.py ${CMAKE_BINARY_DIR}/bin)

# Every image a tutorial shows comes from a command its README carries, and still matches it.
foreach(sample 01_reflection 02_fresnel_water 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr 08_flybox
        99_full_scene)
  add_test(NAME tutorial.images.${sample} COMMAND Python3::Interpreter ${TOOLS}/tutorial_images.py check
           ${PROJECT_SOURCE_DIR}/${sample} ${CMAKE_BINARY_DIR}/bin)
endforeach()

# Outputs and inputs under faults: a full disk for every writer, links, signals, a failed run's step
# directory, standard output, streamed animations, byte-identical files, hostile images read.
# --pixel X,Y: each pass's arithmetic at five pixels of every sample recomputed independently (and
# the clamps of 05's large bump scale and 04's saturated lobes shown), and the parts a sample names
# for a term (02's F, 05's Lz and heights, 06's slice weights) against the term itself.
function(bl_pixel_test name sample)
  add_test(NAME pixel.${name} COMMAND Python3::Interpreter ${TOOLS}/pixel_test.py $<TARGET_FILE:${sample}>
           ${TEST_OUT}/pixel-${name} ${ARGN})
endfunction()
foreach(sample 01_reflection 02_fresnel_water 03_lightmap 06_texture3d 08_flybox)
  bl_pixel_test(${sample} ${sample} -- --size 128x72)
endforeach()
bl_pixel_test(04_lightmap_add.saturated 04_lightmap_add --clamp lobes -- --size 128x72 --time 1 --lobe-gain 4)
bl_pixel_test(05_bumpmap.clamped 05_bumpmap --clamp bump_shifted -- --size 128x72 --time 1 --bump-scale 1.5)
# 05's parts of each term (Lz, the two heights) against its terms: big enough that the height map is
# magnified where the pixels fall (minified, GL reads a mipmap the parts do not model, and says so).
bl_pixel_test(05_bumpmap.parts 05_bumpmap -- --size 480x270 --time 1)
bl_pixel_test(99_full_scene.dvr 99_full_scene -- --size 128x72 --time 10 --dvr 0.5) # read where the resized passes drew
bl_pixel_test(07_dvr 07_dvr -- --size 128x72 --dvr 0.5)
bl_pixel_test(99_full_scene 99_full_scene -- --size 128x72 --time 10)
bl_pixel_test(99_full_scene.reference 99_full_scene -- --size 128x72 --time 10 --method reference)

# The house: the kit includes the kit alone, a lesson the kit, sample.h and modules, the harness the
# kit, itself and 08_flybox's module; no circle among modules (tools/layers.py), and the check fails
# where it must.
add_test(NAME layers.house COMMAND Python3::Interpreter ${TOOLS}/layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.house.fails COMMAND Python3::Interpreter ${TOOLS}/layers_test.py ${PROJECT_SOURCE_DIR})

# Every measured figure in a README written from the committed bench JSON (scripts/figures.py), and
# REPORT.md what scripts/report.py makes of it.
add_test(NAME docs.figures COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/figures.py check)
# Each tutorial's listing of its passes' GL is the source's today (scripts/listings.py).
# The pages' live links: a sample's command is one; a form to fill in (--light-elevation E) is not.
add_test(NAME docs.live_links COMMAND Python3::Interpreter ${TOOLS}/readme_html_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.live_links PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME docs.listings COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/listings.py check)
add_test(NAME docs.figures.fails COMMAND Python3::Interpreter ${TOOLS}/figures_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.listings.fails COMMAND Python3::Interpreter ${TOOLS}/listings_test.py ${PROJECT_SOURCE_DIR})
# The tutorials read as a learner reads them: no sentence over 40 words, a page's mean at most 24,
# and no measured number typed into the prose (tests/tools/prose.py); and the check can fail.
add_test(NAME docs.prose COMMAND Python3::Interpreter ${TOOLS}/prose.py ${PROJECT_SOURCE_DIR})
# Facts once wrong in the tutorials and the report: none may come back.
add_test(NAME docs.retired_facts COMMAND Python3::Interpreter ${TOOLS}/retired_facts.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.prose.fails COMMAND Python3::Interpreter ${TOOLS}/prose_test.py ${PROJECT_SOURCE_DIR})
# The plots (scripts/plot.py, matplotlib) from the committed bench JSON.
add_test(NAME plots.scripts COMMAND Python3::Interpreter ${TOOLS}/plot_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME cli.file_faults COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/file_faults.py
         ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(cli.file_faults PROPERTIES SKIP_RETURN_CODE 77)
# Nothing lost, round 4: outputs that cannot be published found before rendering, published all or
# none, user files in a step directory kept, every ordinary signal, truncated inputs, the display lost.
add_test(NAME cli.nothing_lost COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/nothing_lost.py
         ${CMAKE_BINARY_DIR}/bin)
# Nothing lost, round 5: memory and file-size limits named, a driver's crash in one line of ours, a
# usage error exit 2 whatever backend, every frame of a recording kept under resize and load.
add_test(NAME cli.machine_limits COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/machine_limits.py
         ${CMAKE_BINARY_DIR}/bin)
# A redirected bench says how far it has come, a line at most every 5 s.
add_test(NAME cli.bench_progress COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_progress.py
         ${CMAKE_BINARY_DIR}/bin)
# A step directory replaced whole or not at all; a failed run keeps every old output.
add_test(NAME cli.step_replace COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/step_replace.py
         ${CMAKE_BINARY_DIR}/bin)

# Every backend gives the same pixels; frames are deterministic.
foreach(sample 01_reflection 02_fresnel_water 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr 08_flybox)
  add_test(NAME backends.${sample} COMMAND Python3::Interpreter ${TOOLS}/backends_test.py $<TARGET_FILE:${sample}> --size 160x120)
endforeach()
add_test(NAME backends.99_full_scene COMMAND Python3::Interpreter ${TOOLS}/backends_test.py $<TARGET_FILE:99_full_scene> --size 160x120 --tour --dvr 0.5)

# A window resized and minimised (0x0 framebuffer) mid-run: no GL error, the run ends normally. 07
# resizes its channels and draws a cursor, 99 composes everything.
foreach(sample 01_reflection 07_dvr 99_full_scene)
  add_test(NAME faults.window.${sample} COMMAND Python3::Interpreter ${TOOLS}/window_faults.py $<TARGET_FILE:${sample}>)
endforeach()


# bl_bench_smoke_test(sample [args]): --bench --method all runs and writes JSON with every method
# compared with the truth, the truth's convergence and the frontier's rows (tools/bench_smoke.py; a
# smoke test: two frames each, not a measurement).
function(bl_bench_smoke_test sample)
  add_test(NAME bench.smoke.${sample} COMMAND Python3::Interpreter ${TOOLS}/bench_smoke.py $<TARGET_FILE:${sample}>
           ${TEST_OUT}/bench-${sample}.json ${ARGN})
endfunction()
foreach(sample 01_reflection 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr 08_flybox 99_full_scene)
  bl_bench_smoke_test(${sample})
endforeach()
# 99's full frame has a finite error against its composed reference, and the error budget is printed
# (each ref_* method: one part swapped for its reference, the modules measured from ref_geometry);
# the logo's passes say the level they drew.
add_test(NAME bench.smoke.99_full_scene.budget
  COMMAND sh -c "\"$0\" --headless --size 64x36 --time 3 --bench --method all --bench-warmup 0 --bench-frames 2 --bench-json '${TEST_OUT}/bench-99-budget.json' > '${TEST_OUT}/bench-99-budget.txt' && grep -q '^Error budget' '${TEST_OUT}/bench-99-budget.txt' && \
                 '${Python3_EXECUTABLE}' -c 'import json,sys; d=json.load(open(sys.argv[1])); m={x[\"method\"]: x for x in d[\"methods\"] if \"sweep\" not in x}; e=m[\"full\"][\"error\"]; g=[p for p in m[\"full\"][\"passes\"] if p[\"name\"].startswith(\"logo_\")]; assert g and all(p.get(\"detail\",\"\").startswith(\"logo \") for p in g), g; b={r[\"method\"]: r[\"baseline\"] for r in d[\"error_budget\"][\"rows\"]}; assert b[\"ref_geometry\"] == \"full\" and b[\"ref_logo\"] == \"ref_geometry\", b; assert isinstance(e[\"psnr\"], float) and e[\"rmse\"] > 0, e; assert all(m[k][\"error\"][\"psnr\"] is not None for k in m if k.startswith(\"ref_\")), m; print(\"full against reference: psnr\", e[\"psnr\"])' '${TEST_OUT}/bench-99-budget.json'"
          $<TARGET_FILE:99_full_scene>)

# The bench's CSV beside its JSON.
add_test(NAME bench.smoke.csv
  COMMAND sh -c "\"$0\" --headless --size 64x48 --bench --method depth --bench-warmup 0 --bench-frames 2 --bench-csv '${TEST_OUT}/bench.csv' && \
                 grep -q '^01_reflection,depth,,1,1,,2,' '${TEST_OUT}/bench.csv'"
          $<TARGET_FILE:01_reflection>)

# The web pages (docs/DESIGN.md section 8), in Debian's headless chromium against the native frames:
# labelled web, outside the default run (the test preset leaves the label out); `ctest --preset web`
# runs them after scripts/quickstart.sh web has built build-web/ and installed playwright-core.
set(BL_WEB_DIR ${PROJECT_SOURCE_DIR}/build-web/site)
set(BL_PLAYWRIGHT ${PROJECT_SOURCE_DIR}/web/node_modules)
function(bl_web_test sample)
  add_test(NAME web.${sample} COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/web/web_test.py
           $<TARGET_FILE:${sample}> ${BL_WEB_DIR} ${BL_PLAYWRIGHT} ${ARGN})
  set_tests_properties(web.${sample} PROPERTIES LABELS web TIMEOUT 300 SKIP_RETURN_CODE 77)
endfunction()
foreach(sample 01_reflection 02_fresnel_water 03_lightmap 04_lightmap_add 05_bumpmap 06_texture3d 07_dvr 99_full_scene)
  bl_web_test(${sample} -- --size 160x90)
endforeach()
# 08 has no image test (its frame follows a device): its page flies on the emulator, and a serial
# device is refused in one line.
bl_web_test(08_flybox --interactive-only --flybox -- --size 160x90)
# The same pages in a second browser, Debian's Firefox ESR (WebGL 2 on llvmpipe in a real window
# under Xvfb, through playwright-core's BiDi launcher): every sample's frame against the native one,
# and 05's interactive page (the stepper, a click, the blend fields, a live link, the console).
# Every page of the site under Deque's axe-core (web/node_modules/axe-core): no violation.
add_test(NAME web.axe COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/web/axe_test.py ${BL_WEB_DIR}
         ${BL_PLAYWRIGHT})
set_tests_properties(web.axe PROPERTIES LABELS web TIMEOUT 600 SKIP_RETURN_CODE 77)
add_test(NAME web.firefox COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/web/firefox_test.py
         ${CMAKE_BINARY_DIR}/bin ${BL_WEB_DIR} ${BL_PLAYWRIGHT})
set_tests_properties(web.firefox PROPERTIES LABELS web TIMEOUT 600 SKIP_RETURN_CODE 77)
# The web build's differences live in common/ alone: no sample's main.c and no technique module
# names Emscripten (docs/DESIGN.md section 9).
add_test(NAME web.sources_portable COMMAND sh -c "! grep -n __EMSCRIPTEN__ \"$0\"/[0-9][0-9]_*/*.c \"$0\"/[0-9][0-9]_*/*.h"
         ${PROJECT_SOURCE_DIR})

# 03_lightmap image tests: 256x144 frames against the goldens beside this file (llvmpipe, Debian 12;
# thresholds as for 01: -fail 2/255 on at most 0.2 % of the pixels, -hardfail 0.25).
set(args --size 256x144 --time 1.0)
foreach(method multipass multipass_2x singlepass singlepass_2x)
  bl_image_test(03_lightmap.${method} 03_lightmap 03_lightmap/${method}.png 0.008 0.2 0.25 ${args} --method ${method})
endforeach()
bl_image_test(03_lightmap.along_floor 03_lightmap 03_lightmap/along_floor.png 0.008 0.2 0.25 ${args} --eye 3.0,0.1,3.0 --look -3,0.05,-3)
# (No golden of the fighting itself: its pattern follows the last bit of every vertex, and differs
# between an optimised and a sanitizer build. lightmap_cases.py asserts that it fights.)

add_test(NAME image.03_lightmap.equalities COMMAND Python3::Interpreter ${CMAKE_CURRENT_LIST_DIR}/../lightmap_cases.py 03 $<TARGET_FILE:03_lightmap>)

bl_step_test(03_lightmap.multipass 03_lightmap --expect-passes 3 --expect-blend lightmap=add:dst_color:zero -- --size 128x72 --method multipass)
bl_step_test(03_lightmap.multipass_2x 03_lightmap --expect-passes 3 --expect-blend lightmap=add:dst_color:src_color -- --size 128x72 --method multipass_2x)
bl_step_test(03_lightmap.singlepass 03_lightmap --expect-passes 2 -- --size 128x72 --method singlepass)

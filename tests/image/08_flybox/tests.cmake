# 08_flybox: the room from the flying camera at rest (no device: the keys' neutral state), the
# sample's end-to-end cases over the emulator program, and the step check.
bl_image_test(08_flybox.at_rest 08_flybox 08_flybox/at_rest.png 1.4 0.02 --size 256x144 --time 1.0 --frames 30)
add_test(NAME flybox.sample COMMAND Python3::Interpreter ${CMAKE_CURRENT_LIST_DIR}/../../flybox/sample_cases.py
         $<TARGET_FILE:08_flybox> $<TARGET_FILE:08_flybox_emulator>)
bl_step_test(08_flybox.flybox 08_flybox --expect-passes 1 -- --size 128x72)

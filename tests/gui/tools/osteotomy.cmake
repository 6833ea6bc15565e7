# The osteotomy tool (plugins/osteotomy) in the host, with its 3D view's widgets.
reconsim_gui_test(test_gui_osteotomy OsteotomyToolTest.cpp)
add_dependencies(test_gui_osteotomy reconsim_osteotomy)

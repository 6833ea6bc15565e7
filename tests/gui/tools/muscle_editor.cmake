# The muscle editor tool (plugins/muscle_editor) in the host, and the viewer's
# path point handle.
reconsim_gui_test(test_gui_muscle_editor MuscleEditorTest.cpp)
add_dependencies(test_gui_muscle_editor reconsim_muscle_editor)

# The joint editor tool (plugins/joint_editor) in the host.
reconsim_gui_test(test_gui_joint_editor JointEditorTest.cpp)
add_dependencies(test_gui_joint_editor reconsim_joint_editor)

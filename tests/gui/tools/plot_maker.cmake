# The plot maker tool (plugins/plot_maker) in the host.
reconsim_gui_test(test_gui_plot_maker PlotMakerTest.cpp)
add_dependencies(test_gui_plot_maker reconsim_plot_maker)

# With the joint editor (plugins/joint_editor), when it is built: tools that meet only
# through the session.
if(TARGET reconsim_joint_editor)
  reconsim_gui_test(test_gui_tools_together ToolsTogetherTest.cpp)
  add_dependencies(test_gui_tools_together reconsim_plot_maker reconsim_joint_editor
                   reconsim_muscle_editor)
endif()

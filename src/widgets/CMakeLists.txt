# Qt 6 + VTK 9: the viewport, presenters, timeline and panels. Knows the pipeline, not the app.
file(GLOB TVM_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(tvm_widgets STATIC ${TVM_WIDGETS_SOURCES})
set_target_properties(tvm_widgets PROPERTIES AUTOMOC ON)
target_include_directories(tvm_widgets PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tvm_widgets PUBLIC tvm_pipeline
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonTransforms
  VTK::FiltersCore VTK::FiltersSources VTK::FiltersGeneral
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation
  VTK::InteractionStyle VTK::InteractionWidgets VTK::IOImage)
tvm_warnings(tvm_widgets)
tvm_precompiled_headers(tvm_widgets GUI)
vtk_module_autoinit(TARGETS tvm_widgets MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
# Shipped data compiled in (no install path to look up): the built-in brush presets.
qt_add_resources(tvm_widgets tvm_resources PREFIX /tvm BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/brush_presets.json)
add_subdirectory(xr)

paraview_add_plugin(FrenetKit
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  XML_DOCUMENTATION OFF
  MODULES FrenetKitFilters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/FrenetKitFilters/vtk.module")

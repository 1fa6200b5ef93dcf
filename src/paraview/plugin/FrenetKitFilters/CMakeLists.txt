vtk_module_add_module(FrenetKitFilters FORCE_STATIC CLASSES vtkFrenetFrames vtkFrenetCurve
  SOURCES frenet_arrays.cxx PRIVATE_HEADERS frenet_arrays.h)
# the core library (C11, PIC even when static) inside the plugin
vtk_module_link(FrenetKitFilters PRIVATE frenetkit)
paraview_add_server_manager_xmls(XMLS FrenetFrames.xml)

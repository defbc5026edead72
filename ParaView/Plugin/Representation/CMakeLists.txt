vtk_module_add_module(RayMarch::Representation
  CLASSES vtkRayMarchVolumeRepresentation)
paraview_add_server_manager_xmls(
  XMLS RayMarchVolumeRepresentation.xml)

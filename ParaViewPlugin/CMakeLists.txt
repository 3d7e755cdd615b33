# The ParaView plugin reuses the CrossVol::Filters library built at the top level (no second copy):
# listing it in MODULES (without MODULE_FILES) only adds its client-server wrapping.
paraview_add_plugin(CrossVol
  VERSION             "${PROJECT_VERSION}"
  MODULES             CrossVol::Filters
  SERVER_MANAGER_XML  CrossVolReaders.xml CrossVolFilters.xml
  XML_DOCUMENTATION   OFF)

# The project `wallbench new-plugin NAME` writes (driver/src/new_plugin.cpp fills in the names),
# installed under share/wallbench/templates/plugin.
install(DIRECTORY plugin DESTINATION ${CMAKE_INSTALL_DATADIR}/wallbench/templates)

# Scenarios, experimental data, baselines and the scenario-specific scripts (plots/) the driver uses; installed
# under share/wallbench/experiments so an installed `compare` finds them.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wallbench/experiments
        FILES_MATCHING PATTERN "*.json" PATTERN "*.csv" PATTERN "*.py" PATTERN "*.md")

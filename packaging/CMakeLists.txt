# CPack: DEB and TGZ packages of the app and the CLI, with the desktop entry, AppStream metadata,
# icon and demo case. `cpack -G DEB` in the build folder (or `cpack --preset release`).
install(FILES plasticfit.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES org.plasticfit.PlasticFit.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

set(CPACK_PACKAGE_NAME "plasticfit")
set(CPACK_PACKAGE_VENDOR "PlasticFit developers")
set(CPACK_PACKAGE_CONTACT "PlasticFit developers <maintainers@plasticfit.example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGE_FILE_NAME "plasticfit-${PROJECT_VERSION}-${CMAKE_SYSTEM_PROCESSOR}")
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
# The cohort workflow (share/plasticfit/workflow) runs with Snakemake, locally or on Slurm.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "snakemake, slurm-client")
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE "amd64")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)

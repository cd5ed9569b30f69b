# The demo case (a real T1 scan and a brain template made from the MNI152 maps, with their
# notices) and the application icon.
install(DIRECTORY demo/ DESTINATION ${CMAKE_INSTALL_DATADIR}/plasticfit/demo
  PATTERN make_demo.sh EXCLUDE)
install(FILES icons/plasticfit.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

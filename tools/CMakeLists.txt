# Launchers: hexapod-spy (lcm-spy with our types).
find_file(JCHART2D_JAR jchart2d.jar PATHS /usr/share/java NO_DEFAULT_PATH)
if(NOT JCHART2D_JAR)
  message(WARNING "jchart2d.jar not found (Debian libjchart2d-java): lcm-spy's charts will not work")
  set(JCHART2D_JAR /usr/share/java/jchart2d.jar)
endif()
configure_file(hexapod-spy.in ${PROJECT_BINARY_DIR}/bin/hexapod-spy @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(PROGRAMS ${PROJECT_BINARY_DIR}/bin/hexapod-spy DESTINATION bin COMPONENT station)

# The installed layout, and the data files every program finds next to itself.
#
# Installed (prefix /usr for the Debian packages, /usr/local for `cmake --install`):
#   bin/                   the programs
#   lib/hexapod/           the project's shared libraries (private: found through RUNPATH)
#   share/hexapod/         the data (robot_model/data_files.h lists it)
#   share/java/            the message types jar
#   include/hexapod/       the message headers; share/cmake/hexapod/ the CMake package
#   lib/systemd/system/    the systemd units
# The build tree has the same layout, so a program finds its data and libraries the same way
# from build/bin/ as from /usr/bin/ (<exe>/../share/hexapod, RUNPATH $ORIGIN/../lib/hexapod).
set(HEXAPOD_INSTALL_LIBDIR lib/hexapod)
set(HEXAPOD_INSTALL_DATADIR share/hexapod)
set(HEXAPOD_BUILD_DATADIR ${PROJECT_BINARY_DIR}/${HEXAPOD_INSTALL_DATADIR})

# hexapod_data(DESTINATION sub COMPONENT c FILES f ...)
# Installs the files into share/hexapod/<sub>/ with component c, and links them into
# <build>/share/hexapod/<sub>/ at configure time, so that a build reads the repository's file
# itself (an edit shows at once) through the same path an installed program uses.
function(hexapod_data)
  cmake_parse_arguments(D "" "DESTINATION;COMPONENT" "FILES" ${ARGN})
  file(MAKE_DIRECTORY ${HEXAPOD_BUILD_DATADIR}/${D_DESTINATION})
  foreach(f ${D_FILES})
    get_filename_component(abs ${f} ABSOLUTE)
    get_filename_component(name ${f} NAME)
    file(CREATE_LINK ${abs} ${HEXAPOD_BUILD_DATADIR}/${D_DESTINATION}/${name} SYMBOLIC COPY_ON_ERROR)
  endforeach()
  install(FILES ${D_FILES} DESTINATION ${HEXAPOD_INSTALL_DATADIR}/${D_DESTINATION}
          COMPONENT ${D_COMPONENT})
endfunction()

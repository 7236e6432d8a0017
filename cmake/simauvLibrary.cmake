# simauv_add_library(FOLDER): the static library simauv_FOLDER from FOLDER/*.cc, with
#  - the alias simauv::FOLDER (the name a consumer of the installed package uses),
#  - includes as `#include "FOLDER/x.h"`: the source root in the build tree, include/simauv
#    when installed (its headers go to include/simauv/FOLDER/),
#  - membership of the export set simauvTargets (simauvConfig.cmake).
include(GNUInstallDirs)
function(simauv_add_library folder)
  set(dir ${PROJECT_SOURCE_DIR}/${folder})
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cc)
  file(GLOB headers CONFIGURE_DEPENDS ${dir}/*.h)
  set(target simauv_${folder})
  add_library(${target} STATIC ${sources} ${headers})
  add_library(simauv::${folder} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${folder})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/simauv>)
  install(TARGETS ${target} EXPORT simauvTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/simauv/${folder})
endfunction()

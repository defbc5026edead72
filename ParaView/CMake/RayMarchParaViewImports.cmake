# Debian 12's paraview-dev exports targets whose files ship in python3-paraview (the Python
# modules of VTK and ParaView, pvpython) and the wrapping hierarchy files of its VTK, also in
# python3-paraview. That package cannot be installed beside the project's VTK 9.1 (it conflicts
# with python3-vtk9), so setup.sh unpacks it into RAYMARCH_PARAVIEW_PYTHON_DIR instead.
#
# raymarch_import_paraview_python_targets(): before find_package(ParaView), define the targets
# of each export file that names files absent from /usr, from a copy of that file (and of its
# per-configuration file) in which those paths point into the unpacked package; the original
# file then finds its targets defined and returns without checking its files.
#
# raymarch_point_hierarchies_at_unpacked(): after find_package(ParaView), every module whose
# INTERFACE_vtk_module_hierarchy file is absent gets the unpacked package's copy of it.

function (raymarch_import_paraview_python_targets config_dir unpacked)
  # VTK's exports first: ParaView's refer to them.
  file(GLOB vtk_export_files "${config_dir}/vtk/*-targets.cmake")
  file(GLOB paraview_export_files "${config_dir}/*-targets.cmake")
  set(export_files ${vtk_export_files} ${paraview_export_files})
  foreach (export_file IN LISTS export_files)
    get_filename_component(export_dir "${export_file}" DIRECTORY)
    get_filename_component(export_name "${export_file}" NAME_WE)
    file(GLOB configuration_files "${export_dir}/${export_name}-*.cmake")
    set(redirect OFF)
    foreach (configuration_file IN LISTS configuration_files)
      file(STRINGS "${configuration_file}" locations REGEX "IMPORTED_LOCATION_[A-Z]+ ")
      foreach (location IN LISTS locations)
        string(REGEX REPLACE ".*\"\\\${_IMPORT_PREFIX}(/[^\"]*)\".*" "\\1" relative "${location}")
        if (NOT EXISTS "/usr${relative}" AND EXISTS "${unpacked}/usr${relative}")
          set(redirect ON)
        endif ()
      endforeach ()
    endforeach ()
    if (NOT redirect)
      continue ()
    endif ()
    # The copies keep /usr as their prefix; only python3-paraview's files move.
    set(copy_dir "${CMAKE_BINARY_DIR}/paraview-imports/${export_name}")
    file(MAKE_DIRECTORY "${copy_dir}")
    foreach (file_to_copy IN LISTS export_file configuration_files)
      file(READ "${file_to_copy}" content)
      string(REGEX REPLACE "get_filename_component\\(_IMPORT_PREFIX [^\n]*\n" "" content
        "${content}")
      string(REGEX REPLACE "get_filename_component\\(_realCurr [^\n]*\n" "" content "${content}")
      string(REPLACE "set(_IMPORT_PREFIX \"\")" "" content "${content}")
      string(REPLACE "\${_IMPORT_PREFIX}/lib/python3/"
        "${unpacked}/usr/lib/python3/" content "${content}")
      string(REPLACE "\${_IMPORT_PREFIX}/bin/pvpython" "${unpacked}/usr/bin/pvpython" content
        "${content}")
      get_filename_component(copy_name "${file_to_copy}" NAME)
      file(WRITE "${copy_dir}/${copy_name}" "set(_IMPORT_PREFIX \"/usr\")\n${content}")
    endforeach ()
    include("${copy_dir}/${export_name}.cmake")
  endforeach ()
endfunction ()

function (raymarch_point_hierarchies_at_unpacked config_dir unpacked)
  file(GLOB_RECURSE property_files "${config_dir}/*-vtk-module-properties.cmake")
  foreach (property_file IN LISTS property_files)
    file(STRINGS "${property_file}" lines REGEX "INTERFACE_vtk_module_hierarchy")
    foreach (line IN LISTS lines)
      if (line MATCHES "TARGET \"([^\"]+)\".*_vtk_module_import_prefix}(/[^\"]+)\"")
        set(target "${CMAKE_MATCH_1}")
        set(relative "${CMAKE_MATCH_2}")
        if (TARGET "${target}" AND NOT EXISTS "/usr${relative}"
            AND EXISTS "${unpacked}/usr${relative}")
          set_property(TARGET "${target}"
            PROPERTY INTERFACE_vtk_module_hierarchy "${unpacked}/usr${relative}")
        endif ()
      endif ()
    endforeach ()
  endforeach ()
endfunction ()

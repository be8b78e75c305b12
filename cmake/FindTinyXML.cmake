# FindTinyXML: TinyXML 2.6 (Debian: libtinyxml-dev), the XML parser urdfdom itself uses;
# lc3sim::urdf reads element line numbers with it for error messages. Defines
# TinyXML::TinyXML (built with TIXML_USE_STL, which its users must define too).
find_path(TINYXML_INCLUDE_DIR tinyxml.h)
find_library(TINYXML_LIBRARY tinyxml)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(TinyXML REQUIRED_VARS TINYXML_LIBRARY TINYXML_INCLUDE_DIR)
if(TinyXML_FOUND AND NOT TARGET TinyXML::TinyXML)
  add_library(TinyXML::TinyXML UNKNOWN IMPORTED)
  set_target_properties(TinyXML::TinyXML PROPERTIES IMPORTED_LOCATION ${TINYXML_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${TINYXML_INCLUDE_DIR})
endif()
mark_as_advanced(TINYXML_INCLUDE_DIR TINYXML_LIBRARY)

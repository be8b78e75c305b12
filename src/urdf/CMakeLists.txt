# urdfdom builds the model; tinyxml (which urdfdom itself uses) gives line numbers for errors.
lc3sim_module(urdf
  SOURCES urdf.cpp xacro.cpp
  DEPENDS lc3sim::kinematics
  PRIVATE_DEPENDS urdfdom::urdfdom_model TinyXML::TinyXML
  EXPORT lc3simUrdfTargets)

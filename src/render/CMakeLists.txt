# Figures: OSMesa (offscreen GL), assimp (mesh files), cairo (text, plots), libpng, found in
# cmake/Lc3simDependencies.cmake when LC3SIM_WITH_FIGURES is on. None of them appears in a
# public header.
lc3sim_module(render
  SOURCES image.cpp mesh_library.cpp tessellation.cpp scene_geometry.cpp renderer.cpp
          cairo_canvas.cpp compose.cpp plot.cpp
  DEPENDS lc3sim::kinematics Eigen3::Eigen
  PRIVATE_DEPENDS PkgConfig::OSMESA PkgConfig::CAIRO assimp::assimp PNG::PNG)

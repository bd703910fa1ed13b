# Benchmarks: they print figures and never pass or fail on time.
# bench/mesher (a script) drives tessera, TetGen and Gmsh; delaunay_floor
# times CGAL's plain Delaunay tetrahedralization of a point set, the floor
# under any Delaunay mesher given those points.
add_executable(delaunay_floor delaunay_floor.cpp)
target_link_libraries(delaunay_floor PRIVATE CGAL::CGAL)

// The unit cube in two halves: x < 0.5 extruded hexahedra, x > 0.5 tetrahedra; Gmsh joins
// the tetrahedra to the quadrangles of the shared face x = 0.5 with pyramids.
Point(1) = {0, 0, 0}; Point(2) = {0.5, 0, 0}; Point(3) = {1, 0, 0};
Point(4) = {1, 1, 0}; Point(5) = {0.5, 1, 0}; Point(6) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};
Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1}; Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6}; Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -7}; Plane Surface(2) = {2};
Transfinite Curve{1, 5, 2, 4} = 3;
Transfinite Curve{6, 7, 3} = 4;
Transfinite Surface{1};
Recombine Surface{1};
a[] = Extrude {0, 0, 1} { Surface{1}; Layers{3}; Recombine; };
b[] = Extrude {0, 0, 1} { Surface{2}; };
MeshSize{ PointsOf{ Volume{b[1]}; } } = 0.35;
Physical Surface("left", 1) = {a[5]};
Physical Surface("right", 2) = {b[3]};
Physical Surface("sides", 3) = {1, 2, a[0], b[0], a[2], a[4], b[2], b[4]};
Physical Volume("fluid", 10) = {a[1], b[1]};

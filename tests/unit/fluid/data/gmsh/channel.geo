// A 2D channel [0,2] x [0,0.5] extruded one cell thick (0.1): the left half structured
// quadrangles (hexahedra), the right half triangles (prisms).
h = 0.1;
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {2, 0, 0};
Point(4) = {2, 0.5, 0}; Point(5) = {1, 0.5, 0}; Point(6) = {0, 0.5, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};
Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1}; Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6}; Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -7}; Plane Surface(2) = {2};
Transfinite Curve{1, 5, 2, 4} = 9;
Transfinite Curve{6, 7, 3} = 5;
Transfinite Surface{1};
Recombine Surface{1};
// ex[]: top, volume and the four sides of surface 1, then the same for surface 2
ex[] = Extrude {0, 0, h} { Surface{1, 2}; Layers{1}; Recombine; };
Physical Surface("inlet", 1) = {ex[5]};
Physical Surface("outlet", 2) = {ex[9]};
Physical Surface("walls", 3) = {ex[2], ex[4], ex[8], ex[10]};
Physical Surface("frontAndBack", 4) = {1, 2, ex[0], ex[6]};
Physical Volume("fluid", 10) = {ex[1], ex[7]};

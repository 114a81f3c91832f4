// Unit cube of tetrahedra (OpenCASCADE box: surfaces 1 x=0, 2 x=1, 3 y=0, 4 y=1, 5 z=0, 6 z=1).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
MeshSize{ PointsOf{ Volume{1}; } } = 0.3;
Mesh.ElementOrder = 1;
Physical Surface("inlet", 1) = {1};
Physical Surface("outlet", 2) = {2};
Physical Surface("walls", 3) = {3, 4, 5, 6};
Physical Volume("fluid", 10) = {1};

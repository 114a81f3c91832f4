// The unit cube of cube.geo, coarser and second order: the reader must refuse it.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
MeshSize{ PointsOf{ Volume{1}; } } = 0.6;
Mesh.ElementOrder = 2;
Physical Surface("inlet", 1) = {1};
Physical Surface("outlet", 2) = {2};
Physical Surface("walls", 3) = {3, 4, 5, 6};
Physical Volume("fluid", 10) = {1};

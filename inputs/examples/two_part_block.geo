// A 20 x 20 x 10 mm tread block of two parts: `tread` (the lower 6 mm, 3 layers) and
// `backing` (the upper 4 mm, 2 layers), 8 x 8 cells over the base. Bottom z = 0.
Lx = 0.02; Ly = 0.02; H1 = 0.006; H2 = 0.004;
Point(1) = {-Lx/2, -Ly/2, 0};
Point(2) = {Lx/2, -Ly/2, 0};
Point(3) = {Lx/2, Ly/2, 0};
Point(4) = {-Lx/2, Ly/2, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Transfinite Curve{1, 2, 3, 4} = 9;
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Surface{1};
Recombine Surface{1};
low[] = Extrude {0, 0, H1} { Surface{1}; Layers{3}; Recombine; };
high[] = Extrude {0, 0, H2} { Surface{low[0]}; Layers{2}; Recombine; };
Physical Surface("bottom") = {1};
Physical Surface("top") = {high[0]};
Physical Surface("sides") = {low[2], low[3], low[4], low[5], high[2], high[3], high[4], high[5]};
Physical Volume("tread") = {low[1]};
Physical Volume("backing") = {high[1]};

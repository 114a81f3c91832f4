#!/bin/sh
# SPDX-License-Identifier: LGPL-3.0-or-later
# Writes the .msh test meshes from the .geo files (Gmsh 4.8.4, Debian 12 `apt-get install
# gmsh`). The tests read the stored files; run this only to change them.
set -e
cd "$(dirname "$0")"
# each mesh is made once (4.1 ASCII) and converted, so the three files hold the same mesh
# (meshing again may give another one: the tetrahedra next to pyramids differ run to run)
for g in cube channel mixed; do
  gmsh -3 $g.geo -format msh41 -o ${g}_41.msh
  gmsh -0 ${g}_41.msh -format msh22 -o ${g}_22.msh
  gmsh -0 ${g}_41.msh -format msh41 -bin -o ${g}_41bin.msh
done
gmsh -3 cube_order2.geo -format msh41 -o cube_order2.msh
gmsh -3 cube_nogroup.geo -format msh41 -o cube_nogroup.msh
gmsh -3 cube_order2.geo -format msh22 -bin -o cube_order2_22bin.msh
# truncated copies: the ASCII one inside $Elements, the binary one inside $Nodes
head -n 700 cube_41.msh > cube_truncated.msh
head -c 3000 cube_41bin.msh > cube_truncated_bin.msh

"""What both the layout and the simulator build a house from, below both: the object catalogue
(`catalogue`), library model fitting (`library`), object meshes (`meshes`), wall and floor
geometry (`walls`), floor and wall textures (`textures`, `surfaces`) and the house's meshes and
GLB (`house`). Nothing here reads an artifacts root of its own: callers pass the asset library."""

"""A vectorised numpy z-buffer rasteriser that draws a World's frames as TinyRenderer does.

`sim.renderer: raster` renders with this instead of pybullet's TinyRenderer. It takes the same
view and projection matrices (pybullet's column-major 16-tuples) and reproduces TinyRenderer's
rules, so frames and segmentation masks agree pixel for pixel up to rounding at triangle edges:
- sample points are the integer screen coordinates x = W/2 (ndc_x + 1), y = H/2 (ndc_y + 1),
  a sample on an edge is inside, and output row r is screen row H - 1 - r;
- triangles facing away from the eye are culled, triangles are clipped at the near plane and
  fragments beyond the far plane dropped; the nearest fragment wins, and of faces on one
  plane (an object's overlapping parts, wall ends) the later one, where TinyRenderer z-fights;
- flat shading: each face keeps one colour, ambient + diffuse + specular (exponent 2, the
  reflected light's vertical component, as TinyRenderer computes it), truncated to integers;
- the mask holds body ids (`World.body_to_object` and `World.structure_bodies`), -1 where no
  surface is hit, which is white in the image.

Per house, the triangles are collected once from the same parts the World gives pybullet
(`pipeline.sim.world.shape_faces`: `shape_parts`' faces, in order), grouped by body, with
triangles that can face the eye from no agent position (undersides below eye height, tops
above it) dropped. Per frame: bodies outside the view frustum are skipped, the rest are culled
per triangle, and every covered
(row, triangle) pair becomes a horizontal span of pixels; every fragment keeps the larger of
its 64-bit key (1/w in fixed point above, triangle index below) and the z-buffer's, with 1/w
taken from the face's plane, so that coplanar faces tie exactly. The per-fragment and per-pixel
loops are compiled (`pipeline/sim/kernels.py`, numba); the per-triangle work stays numpy.
"""

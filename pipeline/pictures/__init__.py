"""Every picture the pipeline and `divscene show` draw, one module per picture: `house` (the
top-down plan and the GLB), `grid` (reachable cells over the plan), `episode` (path and frames),
`evaluation` (an agent's path beside the shortest one). `projection` is the plan's (x, z) ->
pixel map they all share; `show` reads the records a picture needs from an artifacts root for
`divscene show`. Domain modules never import from here."""

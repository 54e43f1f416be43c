"""Every picture the pipeline and `divscene show` draw, one module per picture, so a stage imports
only what it draws: `house` (the top-down plan), `house_files` (a house's plan PNG and GLB),
`grid` (reachable cells over the plan), `episode` (path and frames), `evaluation` (an agent's path
beside the shortest one), `frames` and `site` (re-rendered frames, the browsable site).
`projection` is the plan's (x, z) -> pixel map they all share; `show` reads the records a picture
needs from an artifacts root for `divscene show`."""

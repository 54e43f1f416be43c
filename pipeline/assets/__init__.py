"""The asset library: fetch free 3D model libraries, convert their models, index them."""

// placeholder until raster/ has sources

# reconsim_render (filled in by the rendering work).

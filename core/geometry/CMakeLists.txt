# reconsim_geometry: bone-surface algorithms (filled in by the geometry work).

# The tool plugins: one folder each (filled in by the host work).

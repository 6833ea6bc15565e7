# GUI tests (filled in by the host work).

namespace gf { int scenarios_placeholder_symbol = 0; }

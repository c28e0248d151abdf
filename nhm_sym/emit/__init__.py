"""Emission: function specs from plants and designs, CasADi functions, C, the manifest."""

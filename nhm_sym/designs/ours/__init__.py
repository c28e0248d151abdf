"""Our own designs: the reduced case and the complete 10-state system (issue 5)."""

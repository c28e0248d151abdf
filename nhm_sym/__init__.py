"""nhm-sym: symbolic adaptive backstepping for electrohydraulic machines."""

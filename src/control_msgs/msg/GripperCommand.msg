# position: the commanded finger gap (m); max_effort: the force limit (N).
float64 position
float64 max_effort

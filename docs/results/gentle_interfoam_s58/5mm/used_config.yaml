parts:
  gauges:
    still_water_level: 0.1
    transmission: {incident: E1, transmitted: E3, reflection_window: [0.7, 1.6]}

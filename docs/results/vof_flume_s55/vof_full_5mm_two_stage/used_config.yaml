parts:
  gauges:
    still_water_level: 0.14
    transmission: {incident: E1, transmitted: E3, reflection_window: [0.6, 1.6]}

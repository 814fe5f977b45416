name: mini
bounds: [0, 0, 4, 3]
obstacles:
  - {rectangle: {center: [2, 1.5], size: [0.5, 1]}}
  - [[0.5, 0.5], [1, 0.5], [0.8, 1]]
robot:
  footprint: {rectangle: [0.3, 0.2]}
start: [0.3, 0.3, 0]
goal: [3.5, 2.5, 1.57]

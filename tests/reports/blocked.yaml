# A wall across the whole floor: every planner fails on this query (reports must say why).
name: blocked
bounds: [0.0, 0.0, 6.0, 4.0]
obstacles:
  - {rectangle: {center: [3.0, 2.0], size: [0.4, 5.0]}}
robot:
  footprint: {rectangle: [0.5, 0.4]}
start: [1.0, 2.0, 0.0]
goal: [5.0, 2.0, 0.0]

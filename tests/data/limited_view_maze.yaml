# frtree_soak world 146 (maze, seed 1147; --seed 1001 --length 10 --width 6 --fov 270,180,90): a 180 degree
# view in a maze, a corner 4.3 cm from the bound; without the check against what was seen free it drove where
# no scan had looked (FRTree.ALimitedViewNeverPlansIntoSpaceNoScanSaw).
name: maze
bounds: {min: [0, 0], max: [10, 6]}
robot:
  box: {length: 0.3148332345662402, width: 0.23338264475413764}
  model: unicycle
  max_speed: 1.2507449342546855
  max_yaw_rate: 1.421606305425248
sensor: {range: 3.8093432026384786, fov_deg: 180, beams: 700}
start: [5.942940900739233, 5.793434446173526, 2.791277632716537]
goal: [6.910409603823534, 3.402555084145521]
goal_tolerance: 0.3
obstacles:
  - {box: {center: [2, 0.3625], size: [0.1, 0.725], yaw: 0}}
  - {box: {center: [2, 1.6624999999999999], size: [0.1, 0.7749999999999999], yaw: 0}}
  - {box: {center: [8, 1.025], size: [0.1, 2.05], yaw: 0}}
  - {box: {center: [2, 3], size: [0.1, 2.0999999999999996], yaw: 0}}
  - {box: {center: [8, 2.4], size: [0.1, 0.9000000000000001], yaw: 0}}
  - {box: {center: [8, 3.5999999999999996], size: [0.1, 0.8999999999999999], yaw: 0}}
  - {box: {center: [2, 4.975], size: [0.1, 2.05], yaw: 0}}
  - {box: {center: [4, 4.3375], size: [0.1, 0.7749999999999995], yaw: 0}}
  - {box: {center: [4, 5.6375], size: [0.1, 0.7249999999999996], yaw: 0}}
  - {box: {center: [3, 2], size: [2.0999999999999996, 0.1], yaw: 0}}
  - {box: {center: [5, 4], size: [2.0999999999999996, 0.1], yaw: 0}}
  - {box: {center: [7, 4], size: [2.1000000000000005, 0.1], yaw: 0}}

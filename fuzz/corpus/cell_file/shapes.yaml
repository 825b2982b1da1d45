objects:
  - {name: a, shape: sphere, radius: 0.1, pose: {xyz: [1, 0, 0], rpy: [0, 0, 1]}}
  - {name: b, shape: capsule, radius: 0.05, length: 0.2, pose: {xyz: [0, 0, 1]}}
  - {name: c, shape: cylinder, radius: 0.05, length: 0.2, pose: {xyz: [0, 1, 0]}}
tool:
  - {name: t, shape: box, size: [0.01, 0.02, 0.03]}
allowed_contacts: [[a, base]]
ignored_self_pairs: [[link1, link3]]

version: 1
description: >
  A place between two objects: the dialog finds both (asking which red block, since two are red)
  and puts the block on a free spot between them; "between the two green blocks" is a plural
  that names exactly two.
scene: {file: scenes/blocks_six.json}
grounder: adcg
policy: pomdp
turns:
  - user: put the yellow block between the red block and the blue block
    expect: {asks: true}
  - user: 'yes'
    expect: {places: {object: 5, near: [0.5, 0.0]}, says: "between the large red block (1) and the medium blue block (2)"}
  - user: undo
  - user: put the yellow block in between the two green blocks
    expect: {places: {object: 5, near: [0.39, -0.13]}}

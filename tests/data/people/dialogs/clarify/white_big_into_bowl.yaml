version: 1
description: "ambiguous object in a put command"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the white mug in the bowl"
    expect: {"asks": true}
  - user: "the big one please"
    expect: {"after": {"rests_on": [[5, 6]], "unmoved": [1, 2, 3], "held": null}}

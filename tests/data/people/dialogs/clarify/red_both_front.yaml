version: 1
description: "answer with both, a move of two blocks"
scene: {file: ../scenes/redblocks_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the red block in the bowl"
    expect: {"asks": true}
  - user: "both of the ones in the front row"
    expect: {"after": {"rests_on": [[1, 8], [3, 8]], "unmoved": [4, 7], "held": null}}

version: 1
description: "right user: build a tower from a column in a given order, bowl"
scene: {file: ../scenes/columns_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "make a tower of the red blocks: the one nearest me at the bottom, then the middle one, then the far one"
    expect: {"after": {"rests_on": [[2, 1], [3, 2]], "unmoved": [4, 5, 6], "held": null}}
  - user: "put the green block on top"
    expect: {"places": {"object": 5, "onto": 3}}
  - user: "how many blocks are in the right column now?"
    expect: {"says": "2"}
  - user: "put the blue ones in the bowl"
    expect: {"after": {"rests_on": [[4, 7], [6, 7]], "held": null}}
  - user: "and the ball too"
    expect: {"places": {"object": 8, "onto": 7}}

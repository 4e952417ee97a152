version: 1
description: "behind user: match legos to blocks by colour, ask what is underneath"
scene: {file: ../scenes/lego_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "put each lego on the block of the same colour"
    expect: {"after": {"rests_on": [[1, 5], [2, 6], [3, 7]], "unmoved": [4, 5, 6, 7, 8, 9], "held": null}}
  - user: "how many legos are still on the table?"
    expect: {"says": "1"}
  - user: "stick the green lego on the black block"
    expect: {"places": {"object": 4, "onto": 9}, "after": {"rests_on": [[4, 9], [9, 8]]}}
  - user: "what's under the black block?"
    expect: {"says": "purple"}
  - user: "put the red lego back where it was"
    expect: {"places": {"object": 1, "near": [0.38, 0.18]}, "after": {"on_table": [1]}}

version: 1
description: "behind user: move the black block to the end of the row, stack legos, swap"
scene: {file: ../scenes/lego_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "take the black block off the purple one and put it at the left end of the far row"
    expect: {"after": {"left_of": [[9, 5]], "on_table": [9], "unmoved": [5, 6, 7, 8]}}
  - user: "put the red lego on the black block, then the blue lego on the red lego"
    expect: {"places": [{"object": 1, "onto": 9}, {"object": 2, "onto": 1}]}
  - user: "what's on top of the red lego?"
    expect: {"says": "blue"}
  - user: "put the yellow lego on the blue block and the green lego on the yellow block"
    expect: {"after": {"rests_on": [[3, 6], [4, 7]], "held": null}}
  - user: "swap the purple block and the red block"
    expect: {"after": {"moved": [5, 8], "left_of": [[8, 6]], "right_of": [[5, 7]], "on_table": [5, 8], "held": null}}

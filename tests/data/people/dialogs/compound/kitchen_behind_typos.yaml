version: 1
description: "behind user, sloppy typing: duck out and back, balls into the bowl one after another"
scene: {file: ../scenes/kitchen_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "grab teh duck and put it next to the white mug"
    expect: {"after": {"next_to": [[4, 3]], "moved": [4], "unmoved": [3], "held": null}}
  - user: "ok now put it back were it was"
    expect: {"places": {"object": 4, "near": [0.55, 0.22]}}
  - user: "put the orange ball and the green ball in the bowl"
    expect: {"after": {"rests_on": [[6, 5], [7, 5]], "unmoved": [8]}}
  - user: "same with the pink one"
    expect: {"places": {"object": 8, "onto": 5}, "after": {"rests_on": [[8, 5]]}}
  - user: "how many balls r in the bowl"
    expect: {"says": "3"}
  - user: "put the can behind the white mug"
    expect: {"after": {"behind": [[9, 3]], "moved": [9], "unmoved": [3]}}

; s3o bench generate: family tidy-both, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n08-o10-p2-c3-s20822  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 8  goal objects: 10
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=20822, speed=0.4
(define (problem s3o_tidy_both-k1)
  (:domain s3o_tidy_both)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_loc05 - location
    l_loc06 - location
    l_loc07 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
    o_obj04 - item
    o_obj05 - item
    o_obj06 - item
    o_obj07 - item
    o_obj08 - item
    o_obj09 - item
    o_obj10 - item
    lvl0 - level
    lvl1 - level
    lvl2 - level
    lvl3 - level
  )
  (:init
    (robot-at l_start)
    (hand-empty)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc05)
    (at o_obj06 l_loc06)
    (at o_obj07 l_loc07)
    (at o_obj08 l_loc07)
    (at o_obj09 l_loc05)
    (at o_obj10 l_loc06)
    (to-collect o_obj03)
    (to-collect o_obj04)
    (to-collect o_obj05)
    (to-collect o_obj06)
    (to-collect o_obj07)
    (to-collect o_obj08)
    (to-collect o_obj09)
    (to-collect o_obj10)
    (to-place o_obj01)
    (to-place o_obj02)
    (target o_obj01 l_loc07)
    (target o_obj02 l_loc02)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc06)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 290)
    (= (travel l_loc01 l_loc03) 237)
    (= (travel l_loc01 l_loc04) 273)
    (= (travel l_loc01 l_loc05) 349)
    (= (travel l_loc01 l_loc06) 416)
    (= (travel l_loc01 l_loc07) 306)
    (= (travel l_loc01 l_start) 320)
    (= (travel l_loc02 l_loc01) 290)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 301)
    (= (travel l_loc02 l_loc04) 261)
    (= (travel l_loc02 l_loc05) 330)
    (= (travel l_loc02 l_loc06) 445)
    (= (travel l_loc02 l_loc07) 222)
    (= (travel l_loc02 l_start) 375)
    (= (travel l_loc03 l_loc01) 237)
    (= (travel l_loc03 l_loc02) 301)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 304)
    (= (travel l_loc03 l_loc05) 321)
    (= (travel l_loc03 l_loc06) 379)
    (= (travel l_loc03 l_loc07) 311)
    (= (travel l_loc03 l_start) 285)
    (= (travel l_loc04 l_loc01) 273)
    (= (travel l_loc04 l_loc02) 261)
    (= (travel l_loc04 l_loc03) 304)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 379)
    (= (travel l_loc04 l_loc06) 476)
    (= (travel l_loc04 l_loc07) 283)
    (= (travel l_loc04 l_start) 389)
    (= (travel l_loc05 l_loc01) 349)
    (= (travel l_loc05 l_loc02) 330)
    (= (travel l_loc05 l_loc03) 321)
    (= (travel l_loc05 l_loc04) 379)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 334)
    (= (travel l_loc05 l_loc07) 317)
    (= (travel l_loc05 l_start) 320)
    (= (travel l_loc06 l_loc01) 416)
    (= (travel l_loc06 l_loc02) 445)
    (= (travel l_loc06 l_loc03) 379)
    (= (travel l_loc06 l_loc04) 476)
    (= (travel l_loc06 l_loc05) 334)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 439)
    (= (travel l_loc06 l_start) 304)
    (= (travel l_loc07 l_loc01) 306)
    (= (travel l_loc07 l_loc02) 222)
    (= (travel l_loc07 l_loc03) 311)
    (= (travel l_loc07 l_loc04) 283)
    (= (travel l_loc07 l_loc05) 317)
    (= (travel l_loc07 l_loc06) 439)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_start) 377)
    (= (travel l_start l_loc01) 320)
    (= (travel l_start l_loc02) 375)
    (= (travel l_start l_loc03) 285)
    (= (travel l_start l_loc04) 389)
    (= (travel l_start l_loc05) 320)
    (= (travel l_start l_loc06) 304)
    (= (travel l_start l_loc07) 377)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10) (placed o_obj01) (placed o_obj02)))
  (:metric minimize (total-cost)))

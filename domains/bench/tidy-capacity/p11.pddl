; s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n10-o14-p0-c3-s11017  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 10  goal objects: 14
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=11017, speed=0.4
(define (problem s3o_tidy_capacity-k1)
  (:domain s3o_tidy_capacity)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_loc05 - location
    l_loc06 - location
    l_loc07 - location
    l_loc08 - location
    l_loc09 - location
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
    o_obj11 - item
    o_obj12 - item
    o_obj13 - item
    o_obj14 - item
    lvl0 - level
    lvl1 - level
    lvl2 - level
    lvl3 - level
  )
  (:init
    (robot-at l_start)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc05)
    (at o_obj06 l_loc06)
    (at o_obj07 l_loc07)
    (at o_obj08 l_loc08)
    (at o_obj09 l_loc09)
    (at o_obj10 l_loc02)
    (at o_obj11 l_loc09)
    (at o_obj12 l_loc01)
    (at o_obj13 l_loc08)
    (at o_obj14 l_loc04)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc01)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 342)
    (= (travel l_loc01 l_loc03) 390)
    (= (travel l_loc01 l_loc04) 441)
    (= (travel l_loc01 l_loc05) 262)
    (= (travel l_loc01 l_loc06) 309)
    (= (travel l_loc01 l_loc07) 384)
    (= (travel l_loc01 l_loc08) 385)
    (= (travel l_loc01 l_loc09) 383)
    (= (travel l_loc01 l_start) 361)
    (= (travel l_loc02 l_loc01) 342)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 354)
    (= (travel l_loc02 l_loc04) 405)
    (= (travel l_loc02 l_loc05) 397)
    (= (travel l_loc02 l_loc06) 394)
    (= (travel l_loc02 l_loc07) 442)
    (= (travel l_loc02 l_loc08) 442)
    (= (travel l_loc02 l_loc09) 314)
    (= (travel l_loc02 l_start) 386)
    (= (travel l_loc03 l_loc01) 390)
    (= (travel l_loc03 l_loc02) 354)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 254)
    (= (travel l_loc03 l_loc05) 406)
    (= (travel l_loc03 l_loc06) 342)
    (= (travel l_loc03 l_loc07) 335)
    (= (travel l_loc03 l_loc08) 334)
    (= (travel l_loc03 l_loc09) 246)
    (= (travel l_loc03 l_start) 275)
    (= (travel l_loc04 l_loc01) 441)
    (= (travel l_loc04 l_loc02) 405)
    (= (travel l_loc04 l_loc03) 254)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 449)
    (= (travel l_loc04 l_loc06) 376)
    (= (travel l_loc04 l_loc07) 345)
    (= (travel l_loc04 l_loc08) 343)
    (= (travel l_loc04 l_loc09) 292)
    (= (travel l_loc04 l_start) 300)
    (= (travel l_loc05 l_loc01) 262)
    (= (travel l_loc05 l_loc02) 397)
    (= (travel l_loc05 l_loc03) 406)
    (= (travel l_loc05 l_loc04) 449)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 281)
    (= (travel l_loc05 l_loc07) 355)
    (= (travel l_loc05 l_loc08) 356)
    (= (travel l_loc05 l_loc09) 412)
    (= (travel l_loc05 l_start) 354)
    (= (travel l_loc06 l_loc01) 309)
    (= (travel l_loc06 l_loc02) 394)
    (= (travel l_loc06 l_loc03) 342)
    (= (travel l_loc06 l_loc04) 376)
    (= (travel l_loc06 l_loc05) 281)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 277)
    (= (travel l_loc06 l_loc08) 278)
    (= (travel l_loc06 l_loc09) 363)
    (= (travel l_loc06 l_start) 277)
    (= (travel l_loc07 l_loc01) 384)
    (= (travel l_loc07 l_loc02) 442)
    (= (travel l_loc07 l_loc03) 335)
    (= (travel l_loc07 l_loc04) 345)
    (= (travel l_loc07 l_loc05) 355)
    (= (travel l_loc07 l_loc06) 277)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_loc08) 202)
    (= (travel l_loc07 l_loc09) 374)
    (= (travel l_loc07 l_start) 263)
    (= (travel l_loc08 l_loc01) 385)
    (= (travel l_loc08 l_loc02) 442)
    (= (travel l_loc08 l_loc03) 334)
    (= (travel l_loc08 l_loc04) 343)
    (= (travel l_loc08 l_loc05) 356)
    (= (travel l_loc08 l_loc06) 278)
    (= (travel l_loc08 l_loc07) 202)
    (= (travel l_loc08 l_loc08) 0)
    (= (travel l_loc08 l_loc09) 372)
    (= (travel l_loc08 l_start) 262)
    (= (travel l_loc09 l_loc01) 383)
    (= (travel l_loc09 l_loc02) 314)
    (= (travel l_loc09 l_loc03) 246)
    (= (travel l_loc09 l_loc04) 292)
    (= (travel l_loc09 l_loc05) 412)
    (= (travel l_loc09 l_loc06) 363)
    (= (travel l_loc09 l_loc07) 374)
    (= (travel l_loc09 l_loc08) 372)
    (= (travel l_loc09 l_loc09) 0)
    (= (travel l_loc09 l_start) 311)
    (= (travel l_start l_loc01) 361)
    (= (travel l_start l_loc02) 386)
    (= (travel l_start l_loc03) 275)
    (= (travel l_start l_loc04) 300)
    (= (travel l_start l_loc05) 354)
    (= (travel l_start l_loc06) 277)
    (= (travel l_start l_loc07) 263)
    (= (travel l_start l_loc08) 262)
    (= (travel l_start l_loc09) 311)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10) (inhand o_obj11) (inhand o_obj12) (inhand o_obj13) (inhand o_obj14)))
  (:metric minimize (total-cost)))

; s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n06-o08-p0-c3-s10613  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 6  goal objects: 8
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=10613, speed=0.4
(define (problem s3o_tidy_capacity-k1)
  (:domain s3o_tidy_capacity)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_loc05 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
    o_obj04 - item
    o_obj05 - item
    o_obj06 - item
    o_obj07 - item
    o_obj08 - item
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
    (at o_obj06 l_loc01)
    (at o_obj07 l_loc02)
    (at o_obj08 l_loc02)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc04)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 318)
    (= (travel l_loc01 l_loc03) 386)
    (= (travel l_loc01 l_loc04) 428)
    (= (travel l_loc01 l_loc05) 360)
    (= (travel l_loc01 l_start) 383)
    (= (travel l_loc02 l_loc01) 318)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 283)
    (= (travel l_loc02 l_loc04) 310)
    (= (travel l_loc02 l_loc05) 271)
    (= (travel l_loc02 l_start) 277)
    (= (travel l_loc03 l_loc01) 386)
    (= (travel l_loc03 l_loc02) 283)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 278)
    (= (travel l_loc03 l_loc05) 330)
    (= (travel l_loc03 l_start) 311)
    (= (travel l_loc04 l_loc01) 428)
    (= (travel l_loc04 l_loc02) 310)
    (= (travel l_loc04 l_loc03) 278)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 306)
    (= (travel l_loc04 l_start) 274)
    (= (travel l_loc05 l_loc01) 360)
    (= (travel l_loc05 l_loc02) 271)
    (= (travel l_loc05 l_loc03) 330)
    (= (travel l_loc05 l_loc04) 306)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_start) 233)
    (= (travel l_start l_loc01) 383)
    (= (travel l_start l_loc02) 277)
    (= (travel l_start l_loc03) 311)
    (= (travel l_start l_loc04) 274)
    (= (travel l_start l_loc05) 233)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08)))
  (:metric minimize (total-cost)))

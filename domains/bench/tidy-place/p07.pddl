; s3o bench generate: family tidy-place, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n06-o08-p3-c0-s606  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 6  goal objects: 8
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=606, speed=0.4
(define (problem s3o_tidy_place-k1)
  (:domain s3o_tidy_place)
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
  )
  (:init
    (robot-at l_start)
    (hand-empty)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc05)
    (at o_obj06 l_loc03)
    (at o_obj07 l_loc02)
    (at o_obj08 l_loc02)
    (to-collect o_obj04)
    (to-collect o_obj05)
    (to-collect o_obj06)
    (to-collect o_obj07)
    (to-collect o_obj08)
    (to-place o_obj01)
    (to-place o_obj02)
    (to-place o_obj03)
    (target o_obj01 l_loc04)
    (target o_obj02 l_loc03)
    (target o_obj03 l_loc04)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 299)
    (= (travel l_loc01 l_loc03) 300)
    (= (travel l_loc01 l_loc04) 306)
    (= (travel l_loc01 l_loc05) 334)
    (= (travel l_loc01 l_start) 401)
    (= (travel l_loc02 l_loc01) 299)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 372)
    (= (travel l_loc02 l_loc04) 399)
    (= (travel l_loc02 l_loc05) 328)
    (= (travel l_loc02 l_start) 441)
    (= (travel l_loc03 l_loc01) 300)
    (= (travel l_loc03 l_loc02) 372)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 254)
    (= (travel l_loc03 l_loc05) 312)
    (= (travel l_loc03 l_start) 311)
    (= (travel l_loc04 l_loc01) 306)
    (= (travel l_loc04 l_loc02) 399)
    (= (travel l_loc04 l_loc03) 254)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 364)
    (= (travel l_loc04 l_start) 352)
    (= (travel l_loc05 l_loc01) 334)
    (= (travel l_loc05 l_loc02) 328)
    (= (travel l_loc05 l_loc03) 312)
    (= (travel l_loc05 l_loc04) 364)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_start) 323)
    (= (travel l_start l_loc01) 401)
    (= (travel l_start l_loc02) 441)
    (= (travel l_start l_loc03) 311)
    (= (travel l_start l_loc04) 352)
    (= (travel l_start l_loc05) 323)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (placed o_obj01) (placed o_obj02) (placed o_obj03)))
  (:metric minimize (total-cost)))

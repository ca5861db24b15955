; s3o bench generate: family tidy-place, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n05-o06-p2-c0-s506  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 5  goal objects: 6
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=506, speed=0.4
(define (problem s3o_tidy_place-k1)
  (:domain s3o_tidy_place)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
    o_obj04 - item
    o_obj05 - item
    o_obj06 - item
  )
  (:init
    (robot-at l_start)
    (hand-empty)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc02)
    (at o_obj06 l_loc03)
    (to-collect o_obj03)
    (to-collect o_obj04)
    (to-collect o_obj05)
    (to-collect o_obj06)
    (to-place o_obj01)
    (to-place o_obj02)
    (target o_obj01 l_loc04)
    (target o_obj02 l_loc04)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 255)
    (= (travel l_loc01 l_loc03) 336)
    (= (travel l_loc01 l_loc04) 240)
    (= (travel l_loc01 l_start) 243)
    (= (travel l_loc02 l_loc01) 255)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 334)
    (= (travel l_loc02 l_loc04) 216)
    (= (travel l_loc02 l_start) 271)
    (= (travel l_loc03 l_loc01) 336)
    (= (travel l_loc03 l_loc02) 334)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 328)
    (= (travel l_loc03 l_start) 378)
    (= (travel l_loc04 l_loc01) 240)
    (= (travel l_loc04 l_loc02) 216)
    (= (travel l_loc04 l_loc03) 328)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_start) 263)
    (= (travel l_start l_loc01) 243)
    (= (travel l_start l_loc02) 271)
    (= (travel l_start l_loc03) 378)
    (= (travel l_start l_loc04) 263)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (placed o_obj01) (placed o_obj02)))
  (:metric minimize (total-cost)))

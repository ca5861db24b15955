; PDDL problem written by s3o (s3o_compile.emit)
; scene: bus-tables  sha256: 235ee3f3a0c43e9631e577f469d90190175a1cb268d3281dfd27e8eeb129fa8e
; partition rank: 5  locations: 7  goal objects: 7
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_bus_tables-k5)
  (:domain s3o_bus_tables)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_l5 - location
    l_l6 - location
    l_start - location
    o_dish_1 - item
    o_dish_2 - item
    o_dish_3 - item
    o_dish_4 - item
    o_dish_5 - item
    o_dish_6 - item
    o_dish_7 - item
    lvl0 - level
    lvl1 - level
    lvl2 - level
    lvl3 - level
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_2 l_l2)
    (at o_dish_3 l_l3)
    (at o_dish_4 l_l4)
    (at o_dish_5 l_l3)
    (at o_dish_6 l_l5)
    (at o_dish_7 l_l6)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_l1)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 329)
    (= (travel l_l1 l_l3) 367)
    (= (travel l_l1 l_l4) 402)
    (= (travel l_l1 l_l5) 398)
    (= (travel l_l1 l_l6) 451)
    (= (travel l_l1 l_start) 398)
    (= (travel l_l2 l_l1) 329)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 310)
    (= (travel l_l2 l_l4) 322)
    (= (travel l_l2 l_l5) 316)
    (= (travel l_l2 l_l6) 386)
    (= (travel l_l2 l_start) 340)
    (= (travel l_l3 l_l1) 367)
    (= (travel l_l3 l_l2) 310)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 239)
    (= (travel l_l3 l_l5) 358)
    (= (travel l_l3 l_l6) 408)
    (= (travel l_l3 l_start) 402)
    (= (travel l_l4 l_l1) 402)
    (= (travel l_l4 l_l2) 322)
    (= (travel l_l4 l_l3) 239)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 345)
    (= (travel l_l4 l_l6) 381)
    (= (travel l_l4 l_start) 390)
    (= (travel l_l5 l_l1) 398)
    (= (travel l_l5 l_l2) 316)
    (= (travel l_l5 l_l3) 358)
    (= (travel l_l5 l_l4) 345)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 287)
    (= (travel l_l5 l_start) 250)
    (= (travel l_l6 l_l1) 451)
    (= (travel l_l6 l_l2) 386)
    (= (travel l_l6 l_l3) 408)
    (= (travel l_l6 l_l4) 381)
    (= (travel l_l6 l_l5) 287)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_start) 254)
    (= (travel l_start l_l1) 398)
    (= (travel l_start l_l2) 340)
    (= (travel l_start l_l3) 402)
    (= (travel l_start l_l4) 390)
    (= (travel l_start l_l5) 250)
    (= (travel l_start l_l6) 254)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6) (inhand o_dish_7)))
  (:metric minimize (total-cost)))

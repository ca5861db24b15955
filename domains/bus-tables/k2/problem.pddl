; PDDL problem written by s3o (s3o_compile.emit)
; scene: bus-tables  sha256: 235ee3f3a0c43e9631e577f469d90190175a1cb268d3281dfd27e8eeb129fa8e
; partition rank: 2  locations: 8  goal objects: 7
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_bus_tables-k2)
  (:domain s3o_bus_tables)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_l5 - location
    l_l6 - location
    l_l7 - location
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
    (at o_dish_5 l_l5)
    (at o_dish_6 l_l6)
    (at o_dish_7 l_l7)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_l2)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 332)
    (= (travel l_l1 l_l3) 369)
    (= (travel l_l1 l_l4) 401)
    (= (travel l_l1 l_l5) 362)
    (= (travel l_l1 l_l6) 399)
    (= (travel l_l1 l_l7) 453)
    (= (travel l_l1 l_start) 400)
    (= (travel l_l2 l_l1) 332)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 307)
    (= (travel l_l2 l_l4) 320)
    (= (travel l_l2 l_l5) 309)
    (= (travel l_l2 l_l6) 314)
    (= (travel l_l2 l_l7) 385)
    (= (travel l_l2 l_start) 340)
    (= (travel l_l3 l_l1) 369)
    (= (travel l_l3 l_l2) 307)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 235)
    (= (travel l_l3 l_l5) 210)
    (= (travel l_l3 l_l6) 355)
    (= (travel l_l3 l_l7) 404)
    (= (travel l_l3 l_start) 399)
    (= (travel l_l4 l_l1) 401)
    (= (travel l_l4 l_l2) 320)
    (= (travel l_l4 l_l3) 235)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 245)
    (= (travel l_l4 l_l6) 345)
    (= (travel l_l4 l_l7) 381)
    (= (travel l_l4 l_start) 390)
    (= (travel l_l5 l_l1) 362)
    (= (travel l_l5 l_l2) 309)
    (= (travel l_l5 l_l3) 210)
    (= (travel l_l5 l_l4) 245)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 362)
    (= (travel l_l5 l_l7) 415)
    (= (travel l_l5 l_start) 407)
    (= (travel l_l6 l_l1) 399)
    (= (travel l_l6 l_l2) 314)
    (= (travel l_l6 l_l3) 355)
    (= (travel l_l6 l_l4) 345)
    (= (travel l_l6 l_l5) 362)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_l7) 287)
    (= (travel l_l6 l_start) 250)
    (= (travel l_l7 l_l1) 453)
    (= (travel l_l7 l_l2) 385)
    (= (travel l_l7 l_l3) 404)
    (= (travel l_l7 l_l4) 381)
    (= (travel l_l7 l_l5) 415)
    (= (travel l_l7 l_l6) 287)
    (= (travel l_l7 l_l7) 200)
    (= (travel l_l7 l_start) 254)
    (= (travel l_start l_l1) 400)
    (= (travel l_start l_l2) 340)
    (= (travel l_start l_l3) 399)
    (= (travel l_start l_l4) 390)
    (= (travel l_start l_l5) 407)
    (= (travel l_start l_l6) 250)
    (= (travel l_start l_l7) 254)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6) (inhand o_dish_7)))
  (:metric minimize (total-cost)))

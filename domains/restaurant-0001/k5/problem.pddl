; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-0001  sha256: 71561509bf7de10524ee9f506251322962d8e685de9794d01c60c4079be6f394
; partition rank: 5  locations: 5  goal objects: 6
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_restaurant_0001-k5)
  (:domain s3o_restaurant_0001)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_start - location
    o_dish_1 - item
    o_dish_2 - item
    o_dish_3 - item
    o_dish_4 - item
    o_dish_5 - item
    o_dish_6 - item
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_2 l_l2)
    (at o_dish_3 l_l1)
    (at o_dish_4 l_l3)
    (at o_dish_5 l_l3)
    (at o_dish_6 l_l4)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 345)
    (= (travel l_l1 l_l3) 334)
    (= (travel l_l1 l_l4) 266)
    (= (travel l_l1 l_start) 273)
    (= (travel l_l2 l_l1) 345)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 414)
    (= (travel l_l2 l_l4) 279)
    (= (travel l_l2 l_start) 310)
    (= (travel l_l3 l_l1) 334)
    (= (travel l_l3 l_l2) 414)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 345)
    (= (travel l_l3 l_start) 305)
    (= (travel l_l4 l_l1) 266)
    (= (travel l_l4 l_l2) 279)
    (= (travel l_l4 l_l3) 345)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_start) 241)
    (= (travel l_start l_l1) 273)
    (= (travel l_start l_l2) 310)
    (= (travel l_start l_l3) 305)
    (= (travel l_start l_l4) 241)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6)))
  (:metric minimize (total-cost)))

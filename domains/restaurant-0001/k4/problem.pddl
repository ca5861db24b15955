; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-0001  sha256: 71561509bf7de10524ee9f506251322962d8e685de9794d01c60c4079be6f394
; partition rank: 4  locations: 6  goal objects: 6
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_restaurant_0001-k4)
  (:domain s3o_restaurant_0001)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_l5 - location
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
    (at o_dish_3 l_l3)
    (at o_dish_4 l_l4)
    (at o_dish_5 l_l5)
    (at o_dish_6 l_l2)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 285)
    (= (travel l_l1 l_l3) 221)
    (= (travel l_l1 l_l4) 322)
    (= (travel l_l1 l_l5) 368)
    (= (travel l_l1 l_start) 288)
    (= (travel l_l2 l_l1) 285)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 264)
    (= (travel l_l2 l_l4) 344)
    (= (travel l_l2 l_l5) 380)
    (= (travel l_l2 l_start) 244)
    (= (travel l_l3 l_l1) 221)
    (= (travel l_l3 l_l2) 264)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 321)
    (= (travel l_l3 l_l5) 366)
    (= (travel l_l3 l_start) 267)
    (= (travel l_l4 l_l1) 322)
    (= (travel l_l4 l_l2) 344)
    (= (travel l_l4 l_l3) 321)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 264)
    (= (travel l_l4 l_start) 302)
    (= (travel l_l5 l_l1) 368)
    (= (travel l_l5 l_l2) 380)
    (= (travel l_l5 l_l3) 366)
    (= (travel l_l5 l_l4) 264)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_start) 336)
    (= (travel l_start l_l1) 288)
    (= (travel l_start l_l2) 244)
    (= (travel l_start l_l3) 267)
    (= (travel l_start l_l4) 302)
    (= (travel l_start l_l5) 336)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6)))
  (:metric minimize (total-cost)))

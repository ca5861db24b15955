% s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: synthetic-n03-2  sha256: 0000000000000000000000000000000000000000000000000000000000000000
% partition rank: 1  locations: 3  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: delta=5.0, gamma=20.0, seed=304, speed=0.4
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_obj01,l_loc01).
at(o_obj02,l_loc02).
at(o_obj03,l_loc01).
bound(518).
end_regret(l_loc01,33).
end_regret(l_loc02,22).
end_regret(l_start,0).
leg(l_loc01,l_loc02,259).
leg(l_loc02,l_loc01,259).
leg(l_start,l_loc01,281).
leg(l_start,l_loc02,292).
regret(l_loc01,l_loc02,0).
regret(l_loc02,l_loc01,0).
regret(l_start,l_loc01,0).
regret(l_start,l_loc02,0).

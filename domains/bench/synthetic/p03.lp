% s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: synthetic-n03-3  sha256: 0000000000000000000000000000000000000000000000000000000000000000
% partition rank: 1  locations: 3  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: delta=5.0, gamma=20.0, seed=305, speed=0.4
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_obj01,l_loc01).
at(o_obj02,l_loc02).
at(o_obj03,l_loc01).
bound(570).
end_regret(l_loc01,85).
end_regret(l_loc02,0).
end_regret(l_start,18).
leg(l_loc01,l_loc02,294).
leg(l_loc02,l_loc01,294).
leg(l_start,l_loc01,276).
leg(l_start,l_loc02,361).
regret(l_loc01,l_loc02,0).
regret(l_loc02,l_loc01,0).
regret(l_start,l_loc01,0).
regret(l_start,l_loc02,0).

"""The world the robot lives in: occupancy maps, geodesic distances, the overhead image, arm geometry."""

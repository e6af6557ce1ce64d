"""What every manipulation domain shares: table and cylinder geometry, grasps, the pick-and-place
refiner, and the independent replay of a solution. No domain package imports another; they all
import from here."""

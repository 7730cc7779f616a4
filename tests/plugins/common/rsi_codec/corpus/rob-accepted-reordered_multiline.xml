<?xml version="1.0"?>
<!-- from a simulator -->
<Rob TYPE="KUKA">
  <IPOC> 17 </IPOC>
  <Delay D="3"/>
  <RSol C='6' B='5' A='4' Z='3' Y='2' X='1'/>
	<RIst X="1." Y=".5" Z="+3" A="-0" B="1e1" C="6"></RIst>
</Rob>

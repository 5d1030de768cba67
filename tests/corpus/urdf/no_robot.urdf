<robo name="x"><link name="a"/></robo>

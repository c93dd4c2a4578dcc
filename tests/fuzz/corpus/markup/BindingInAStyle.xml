<ui>
  <data><value name="o" type="number"/></data>
  <style selector="button" opacity="{o}"/>
  <button/>
</ui>
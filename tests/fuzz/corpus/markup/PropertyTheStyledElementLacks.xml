<ui>
  <style selector="label" bevel="flat"/>
  <label/>
</ui>